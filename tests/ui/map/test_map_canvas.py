"""Rendering of the map canvas: what is drawn matches the model, level of detail, layers,
opening files (dialog path, drag and drop, recent list), search."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDragEnterEvent, QDropEvent, QImage
from PySide6.QtWidgets import QApplication

from kctool.maps import load_map
from kctool.maps.demo_site import synthetic_site
from kctool.maps.model import AREA_CLASSES
from kctool.ui.map import style
from kctool.ui.map.recent import RecentMaps
from kctool.ui.map.view import MapView, point_class_key

from mapcanvas_helpers import QR, WAREHOUSE


def expected_counts(site) -> dict:  # noqa: ANN001
    by_class = dict.fromkeys(style.POINT_CLASS_ORDER, 0)
    for p in site.points:
        by_class[point_class_key(p.class_name)] += 1
    areas = {k: sum(1 for a in site.areas if isinstance(a, AREA_CLASSES[k]) and len(a.vertices) >= 3)
             for k in style.AREA_ORDER}
    return {"points": by_class, "curves": sum(not c.is_forbidden for c in site.curves),
            "forbidden": sum(c.is_forbidden for c in site.curves), "areas": areas}


def drawn_pixels(view: MapView) -> int:
    img = view.grab().toImage().convertToFormat(QImage.Format.Format_RGB32)
    arr = np.frombuffer(img.constBits(), dtype=np.uint32, count=img.width() * img.height())
    return int(np.count_nonzero(arr != np.bincount(arr & 0xFFFFFF).argmax() | 0xFF000000))


@pytest.mark.parametrize("path", [WAREHOUSE, QR], ids=["warehouse", "qr"])
def test_demo_maps_render_with_counts_matching_the_model(view, path) -> None:  # noqa: ANN001
    site = view.load_map(path)
    assert view.counts() == expected_counts(site)
    assert sum(view.counts()["points"].values()) == len(site.points)
    assert drawn_pixels(view) > 5000


@pytest.mark.shared
def test_the_field_sample_renders(view, field_map_path) -> None:  # noqa: ANN001
    site = view.load_map(field_map_path)
    assert view.counts() == expected_counts(site)
    assert view.counts()["points"]["LandMark"] == len(site.points) == 3
    view.grab()


def test_load_map_takes_a_model_and_fits_it(view) -> None:  # noqa: ANN001
    site = load_map(WAREHOUSE)
    got = []
    view.map_loaded.connect(got.append)
    assert view.load_map(site) is site
    assert got == [site]
    (x0, x1), (y0, y1) = view.view_box.viewRange()
    r = view.map_bounds()
    assert x0 <= r.left() and x1 >= r.right() and y0 <= r.top() and y1 >= r.bottom()


def test_labels_and_arrows_follow_the_zoom(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    site = v.site
    v.view_box.setRange(xRange=(-500, 500), yRange=(-500, 500), padding=0)  # far out
    v.grab()
    assert v.arrows.last_count == 0
    p = site.point(40)
    v.view_box.setRange(xRange=(p.x - 8, p.x + 8), yRange=(p.y - 6, p.y + 6), padding=0)
    v.grab()
    assert 0 < v.labels.last_count <= style.LABEL_MAX_POINTS
    assert v.arrows.last_count > 0


def test_large_map_uses_dots_labels_off_and_a_coarse_level(qtbot, monkeypatch, view) -> None:  # noqa: ANN001
    site = synthetic_site(6000, 7000)
    monkeypatch.setattr(style, "DOTS_ABOVE", 2000)
    view.load_map(site)
    view.grab()
    lm = view.points["LandMark"]
    assert lm.mode == "dots"
    assert view.labels.last_count == 0  # thousands in view: no labels at all
    coarse = view.curves.last_level
    p = site.points[3000]
    view.view_box.setRange(xRange=(p.x - 6, p.x + 6), yRange=(p.y - 4, p.y + 4), padding=0)
    view.grab()
    assert lm.mode == "symbols"
    assert view.labels.last_count > 0
    assert view.curves.last_level < coarse
    level_total = sum(t.vertices for t in view.curves._level(view.curves.last_level))
    assert view.curves.last_vertices < level_total / 2  # only the tiles in view are drawn


def test_layer_switches_hide_items(warehouse_view) -> None:  # noqa: ANN001
    v = warehouse_view
    v.set_layer_visible("points", False)
    assert not any(layer.isVisible() for layer in v.points.values())
    v.set_layer_visible("points", True)
    v.set_layer_visible("point:ChargePoint", False)
    assert v.points["LandMark"].isVisible() and not v.points["ChargePoint"].isVisible()
    v.set_layer_visible("area:examine_area", False)
    assert not v.areas["examine_area"].isVisible() and v.areas["divide_area"].isVisible()
    with pytest.raises(KeyError):
        v.set_layer_visible("nonsense", False)


def test_legend_check_boxes_drive_the_view(panel) -> None:  # noqa: ANN001
    panel.load_map(WAREHOUSE)
    panel.layers.set_checked("curves", False)
    assert not panel.view.curves.isVisible() and not panel.view.forbidden.isVisible()
    panel.layers.set_checked("arrows", False)
    assert not panel.view.arrows.isVisible()
    panel.layers.set_checked("curves", True)
    assert panel.view.curves.isVisible()
    assert "(145)" in panel.layers._items["point:LandMark"].text()


def test_open_file_updates_the_persisted_recent_list(panel, qsettings, qtbot, tmp_path) -> None:  # noqa: ANN001
    for path in (WAREHOUSE, QR, WAREHOUSE):  # each file loads in the worker; wait for it
        with qtbot.waitSignal(panel.load_finished, timeout=10_000) as done:
            assert panel.open_file(path)
        assert done.args == [True]
    again = RecentMaps(qsettings)
    assert again.paths() == [str(WAREHOUSE), str(QR)]
    assert [a.text() for a in panel.recent_menu.actions()][:2] == ["demo-warehouse.xmap", "demo-qr.xmap"]


def test_a_bad_file_is_reported_not_raised(panel, qtbot, tmp_path) -> None:  # noqa: ANN001
    bad = tmp_path / "broken.xmap"
    bad.write_text("<root><advanced_point id='x'", encoding="utf-8")
    with qtbot.waitSignal(panel.view.load_failed, timeout=5000):
        panel.open_file(bad)  # the load starts in the worker, the failure arrives as a signal
    assert panel.view.site is None
    assert "broken.xmap" in panel.info.text()


def test_dropping_a_map_file_opens_it(view, qtbot) -> None:  # noqa: ANN001
    md = QMimeData()
    md.setUrls([QUrl.fromLocalFile(str(WAREHOUSE))])
    pos = QPointF(100, 100)
    enter = QDragEnterEvent(pos, Qt.DropAction.CopyAction, md,
                            Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier)
    QApplication.sendEvent(view.viewport(), enter)
    assert enter.isAccepted()
    drop = QDropEvent(pos, Qt.DropAction.CopyAction, md, Qt.MouseButton.NoButton,
                      Qt.KeyboardModifier.NoModifier)
    with qtbot.waitSignal(view.map_loaded, timeout=3000):
        QApplication.sendEvent(view.viewport(), drop)
    assert view.site is not None and len(view.site.points) == 153


def test_search_centres_and_highlights(panel, qtbot) -> None:  # noqa: ANN001
    panel.load_map(WAREHOUSE)
    p = panel.view.site.point(77)
    panel.search.setText(p.name or "77")
    qtbot.keyClick(panel.search, Qt.Key.Key_Return)
    (x0, x1), (y0, y1) = panel.view.view_box.viewRange()
    assert (x0 + x1) / 2 == pytest.approx(p.x, abs=0.01)
    assert (y0 + y1) / 2 == pytest.approx(p.y, abs=0.01)
    assert panel.view.picks.highlight == (p.x, p.y)
    assert panel.view.find_point("77").id == 77
    assert panel.view.find_point("no such point") is None
    assert panel.search_model.rowCount() == 153
