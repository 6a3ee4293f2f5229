"""`validate` lists at most MAX_PER_KIND issues of a code and counts the rest in one line."""

from __future__ import annotations

import dataclasses

from kctool.maps import validate
from kctool.maps.demo_site import demo_warehouse
from kctool.maps.validate import MAX_PER_KIND


def _many_duplicates(n: int):
    site = demo_warehouse()
    p = site.points[0]
    return dataclasses.replace(site, points=site.points + tuple(dataclasses.replace(p, line=10 + k) for k in range(n)))


def test_repeated_issues_are_capped_with_a_count():
    site = _many_duplicates(5000)
    report = validate(site)
    dup = [i for i in report.issues if i.code == "duplicate-id"]
    assert len(dup) == MAX_PER_KIND + 1
    assert dup[-1].summary and dup[-1].severity == "error"
    assert dup[-1].message == f"… and {5000 - MAX_PER_KIND:,} more of this kind"
    assert report.count("duplicate-id") == 5000 and not report.ok
    assert "4,980 more of this kind" in report.lines()[-1]


def test_uncapped_lists_everything_and_small_maps_are_unchanged():
    site = _many_duplicates(50)
    assert len([i for i in validate(site, max_per_kind=None).issues if i.code == "duplicate-id"]) == 50
    clean = validate(demo_warehouse())
    assert clean.suppressed == {} and not any(i.summary for i in clean.issues)
