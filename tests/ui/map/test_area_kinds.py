"""Every declared map area kind has its style and legend label, so none is silently never drawn."""

from __future__ import annotations

from kctool.maps.model import AREA_KINDS
from kctool.ui.map import models, style


def missing_styles(tags, styles, labels) -> list[str]:  # noqa: ANN001
    """The kinds of `tags` that would not be drawn (no style) or listed (no legend label)."""
    return [t for t in tags if t not in styles or t not in labels]


def test_every_area_kind_has_a_style_and_a_label():
    tags = [cls.tag for cls in AREA_KINDS]
    assert missing_styles(tags, style.AREA_STYLES, models._AREA_LABELS) == []
    assert set(style.AREA_ORDER) == set(tags)  # drawn, each once
    assert len(style.AREA_ORDER) == len(tags)


def test_a_kind_without_a_style_is_reported():
    tags = [cls.tag for cls in AREA_KINDS] + ["parking_area"]
    assert missing_styles(tags, style.AREA_STYLES, models._AREA_LABELS) == ["parking_area"]
