"""The canvas's zoom path: tiles tessellated once per scale band and only where shown, a frame
that never waits for more than its build budget (coarser tiles stand in, then refine), arrows
placed without tessellating, point symbols without a per-point item."""

from __future__ import annotations

import numpy as np
from PySide6.QtWidgets import QGraphicsItem

from kctool.maps import geometry_of
from kctool.maps.demo_site import synthetic_site
from kctool.ui.map import layers


def zoom_to(view, x, y, half):  # noqa: ANN001
    view.view_box.setRange(xRange=(x - half, x + half), yRange=(y - half * 0.7, y + half * 0.7), padding=0)
    view.grab()


def test_a_scale_band_is_tessellated_once_and_only_in_view(view) -> None:  # noqa: ANN001
    site = synthetic_site(6000, 7000)
    view.load_map(site)
    view.grab()
    curves = view.curves
    p = site.points[3000]
    zoom_to(view, p.x, p.y, 8)
    step = curves.last_level
    built = dict(curves._built[step])  # noqa: SLF001
    assert 0 < len(built) < len(curves._tile_curves) / 4  # noqa: SLF001 - only the tiles in view
    zoom_to(view, p.x + 0.5, p.y, 7)  # same band: nothing tessellated again
    assert curves.last_level == step
    assert {k: t for k, t in curves._built[step].items() if k in built} == built  # noqa: SLF001
    assert all(curves._built[step][k] is built[k] for k in built)  # noqa: SLF001


def test_a_frame_over_budget_draws_coarser_tiles_then_refines(qtbot, view, monkeypatch) -> None:  # noqa: ANN001
    site = synthetic_site(6000, 7000)
    view.load_map(site)
    view.grab()  # the whole map: the coarse level exists everywhere
    monkeypatch.setattr(layers.CurveLayer, "BUILD_MS", 0.0)
    curves = view.curves
    p = site.points[3000]
    zoom_to(view, p.x, p.y, 30)
    step = curves.last_level
    visible = [k for k, r in enumerate(curves._tile_rects) if r.intersects(curves.viewRect())]  # noqa: SLF001
    assert len(visible) > 2
    assert len(curves._built.get(step, {})) == 1  # noqa: SLF001 - the frame did not wait: coarser tiles stood in
    assert curves._refine_pending  # noqa: SLF001
    for _ in range(40):  # each later frame refines (at least one tile per frame)
        qtbot.wait(5)
        view.grab()
        if not curves._refine_pending:  # noqa: SLF001
            break
    assert set(visible) <= set(curves._built[step])  # noqa: SLF001


def test_geometry_samples_a_subset_as_the_whole(view) -> None:  # noqa: ANN001
    geo = geometry_of(synthetic_site(300, 360))
    whole = geo.paths(0.12)
    subset = np.array([5, 17, 200])
    part = geo.sample(subset, 0.12)
    for j, c in enumerate(subset):
        a, b = whole.offsets[c], whole.offsets[c + 1]
        pa, pb = part.offsets[j], part.offsets[j + 1]
        assert np.allclose(whole.x[a:b], part.x[pa:pb]) and np.allclose(whole.y[a:b], part.y[pa:pb])
        assert set(part.curve_index[pa:pb]) == {c}


def test_arrow_midpoints_lie_halfway_along_each_curve(view) -> None:  # noqa: ANN001
    site = synthetic_site(600, 720)
    view.load_map(site)
    geo = geometry_of(site)
    fine = geo.paths(0.005)
    arrows = view.arrows
    n = fine.offsets[1:] - fine.offsets[:-1]  # points per curve; sampling is even in the parameter
    j0 = fine.offsets[:-1] + (n - 1) // 2
    j1 = j0 + 1
    odd = (n - 1) % 2 == 1  # an odd number of segments: the middle is inside segment j0
    ok = arrows._ok  # noqa: SLF001
    assert ok.mean() > 0.95
    got = arrows._mid[ok]  # noqa: SLF001
    want = np.stack([np.where(odd, (fine.x[j0] + fine.x[j1]) / 2, fine.x[j0]),
                     np.where(odd, (fine.y[j0] + fine.y[j1]) / 2, fine.y[j0])], 1)[ok]
    assert np.abs(got - want).max() < 0.02  # metres
    d = np.stack([fine.x[j1] - fine.x[j0], fine.y[j1] - fine.y[j0]], 1)[ok]
    d /= np.hypot(d[:, 0], d[:, 1])[:, None]
    assert (np.einsum("ij,ij->i", d, arrows._dir[ok]) > 0.99).all()  # noqa: SLF001 - start → end


def test_point_symbols_need_no_item_per_point(view) -> None:  # noqa: ANN001
    site = synthetic_site(6000, 7000)
    view.load_map(site)
    p = site.points[3000]
    zoom_to(view, p.x, p.y, 8)
    lm = view.points["LandMark"]
    assert lm.mode == "symbols"
    assert not [c for c in lm.childItems() if isinstance(c, QGraphicsItem)]
    img = view.grab().toImage()
    assert img.width() > 0
