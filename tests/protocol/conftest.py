"""Protocol test setup: `both_codec_paths` runs a test with the codec's generated fast paths
and again with them off (everything through the general, diagnosing code)."""

from __future__ import annotations

import pytest

from kctool import protocol as p


@pytest.fixture(params=[True, False], ids=["fast", "general"])
def both_codec_paths(request):
    old = p.set_fast_paths(request.param)
    yield request.param
    p.set_fast_paths(old)
