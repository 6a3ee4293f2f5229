"""Item models of the map dock, apart from its widgets.

* `LayerModel` — the legend and the layer toggles in one tree: each row has the swatch of what
  it draws, a count, and a check box. Checking a row emits `layer_toggled(key, visible)`.
* `PointSearchModel` — one row per point ("id  name") for the search completer; the id is in
  `Qt.UserRole`.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from PySide6.QtCore import (
    QT_TRANSLATE_NOOP,
    QAbstractListModel,
    QCoreApplication,
    QModelIndex,
    QPointF,
    QRectF,
    Qt,
    Signal,
)
from PySide6.QtGui import QBrush, QColor, QIcon, QPainter, QPainterPath, QPen, QPixmap, QStandardItem, QStandardItemModel

from kctool.maps import SiteMap
from kctool.ui.map import style
from kctool.ui.map.layers import colour

KEY_ROLE = Qt.ItemDataRole.UserRole + 1
ICON_PX = 16


def _tr(text: str) -> str:
    return QCoreApplication.translate("MapLayers", text)


# -- swatches -----------------------------------------------------------------------------------
def _pixmap(draw: Callable[[QPainter], None]) -> QIcon:
    pm = QPixmap(ICON_PX, ICON_PX)
    pm.fill(Qt.GlobalColor.transparent)
    p = QPainter(pm)
    p.setRenderHint(QPainter.RenderHint.Antialiasing, True)
    draw(p)
    p.end()
    return QIcon(pm)


def symbol_icon(symbol: str, fill: str, outline: str, size: float = 11.0) -> QIcon:
    from pyqtgraph.graphicsItems.ScatterPlotItem import Symbols

    def draw(p: QPainter) -> None:
        p.translate(ICON_PX / 2, ICON_PX / 2)
        p.scale(size, size)
        pen = QPen(colour(outline))
        pen.setCosmetic(True)
        pen.setWidthF(1.2)
        p.setPen(pen)
        p.setBrush(QBrush(colour(fill)))
        p.drawPath(Symbols[symbol])
    return _pixmap(draw)


def line_icon(spec: str, *, dashed: bool = False, width: float = 2.0) -> QIcon:
    def draw(p: QPainter) -> None:
        pen = QPen(colour(spec), width)
        if dashed:
            pen.setDashPattern([2.0, 1.5])
        p.setPen(pen)
        p.drawLine(QPointF(1, ICON_PX - 3), QPointF(ICON_PX - 1, 3))
    return _pixmap(draw)


def area_icon(fill: str, outline: str) -> QIcon:
    def draw(p: QPainter) -> None:
        c = colour(fill)
        c.setAlpha(min(255, c.alpha() * 3))
        p.setPen(QPen(colour(outline), 1.2))
        p.setBrush(QBrush(c))
        p.drawRect(QRectF(2, 3, ICON_PX - 4, ICON_PX - 6))
    return _pixmap(draw)


def arrow_icon(spec: str, *, with_body: bool = False) -> QIcon:
    def draw(p: QPainter) -> None:
        if with_body:
            p.setPen(QPen(QColor(255, 255, 255), 1))
            p.setBrush(QBrush(colour(spec)))
            p.drawRoundedRect(QRectF(1, 4, 11, 8), 2, 2)
        path = QPainterPath()
        path.moveTo(ICON_PX - 1, ICON_PX / 2)
        path.lineTo(ICON_PX - 7, ICON_PX / 2 - 4)
        path.lineTo(ICON_PX - 5.5, ICON_PX / 2)
        path.lineTo(ICON_PX - 7, ICON_PX / 2 + 4)
        path.closeSubpath()
        p.setPen(Qt.PenStyle.NoPen)
        p.setBrush(QBrush(QColor(255, 255, 255) if with_body else colour(spec)))
        p.drawPath(path)
    return _pixmap(draw)


def trail_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        for i in range(4):
            c = colour(spec)
            c.setAlphaF(0.25 + 0.25 * i)
            p.setPen(QPen(c, 2.5))
            x = 1 + i * 3.5
            p.drawLine(QPointF(x, ICON_PX - 3 - i * 2.5), QPointF(x + 3.5, ICON_PX - 5.5 - i * 2.5))
    return _pixmap(draw)


def text_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        p.setPen(colour(spec))
        f = p.font()
        f.setPixelSize(11)
        f.setBold(True)
        p.setFont(f)
        p.drawText(QRectF(0, 0, ICON_PX, ICON_PX), Qt.AlignmentFlag.AlignCenter, "12")
    return _pixmap(draw)


def flag_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        p.setPen(QPen(colour(spec), 1.6))
        p.drawLine(QPointF(4, 14), QPointF(4, 2))
        path = QPainterPath()
        path.moveTo(4, 2)
        path.lineTo(14, 5.5)
        path.lineTo(4, 9)
        path.closeSubpath()
        p.setPen(QPen(QColor(20, 20, 20), 0.8))
        p.setBrush(QBrush(colour(spec)))
        p.drawPath(path)
    return _pixmap(draw)


def pose_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        p.setPen(QPen(colour(spec), 2.2))
        p.setBrush(Qt.BrushStyle.NoBrush)
        p.drawEllipse(QPointF(4.5, 11.5), 2.6, 2.6)
        p.drawLine(QPointF(6.5, 9.5), QPointF(12, 4))
        head = QPainterPath()
        a = math.radians(-45)
        tip = QPointF(14.5, 1.5)
        head.moveTo(tip)
        for da in (150, -150):
            r = math.radians(da) + a
            head.lineTo(tip.x() + 6 * math.cos(r), tip.y() + 6 * math.sin(r))
        head.closeSubpath()
        p.setPen(Qt.PenStyle.NoPen)
        p.setBrush(QBrush(colour(spec)))
        p.drawPath(head)
    return _pixmap(draw)


def path_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        p.setPen(QPen(colour(spec), 2.2))
        p.drawPolyline([QPointF(2, 13), QPointF(7, 6), QPointF(14, 9)])
        p.setBrush(QBrush(colour(spec)))
        p.setPen(QPen(QColor(20, 20, 20), 0.8))
        for x, y in ((2, 13), (7, 6), (14, 9)):
            p.drawEllipse(QPointF(x, y), 2.2, 2.2)
    return _pixmap(draw)


def spot_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        p.setPen(QPen(colour("#8796a8"), 1.6))
        p.drawLine(QPointF(1, 12), QPointF(15, 12))
        d = QPainterPath()
        d.moveTo(8, 7)
        d.lineTo(12, 11)
        d.lineTo(8, 15)
        d.lineTo(4, 11)
        d.closeSubpath()
        p.setPen(QPen(QColor(20, 20, 20), 0.8))
        p.setBrush(QBrush(colour(spec)))
        p.drawPath(d)
        p.setPen(QPen(colour(spec), 1.8))
        p.drawLine(QPointF(8, 7), QPointF(14, 2))
    return _pixmap(draw)


def select_icon(spec: str) -> QIcon:
    def draw(p: QPainter) -> None:
        path = QPainterPath()
        path.moveTo(4, 2)
        path.lineTo(4, 14)
        path.lineTo(7, 11)
        path.lineTo(9.5, 15)
        path.lineTo(11.5, 14)
        path.lineTo(9, 10)
        path.lineTo(13, 10)
        path.closeSubpath()
        p.setPen(QPen(QColor(30, 30, 30), 1))
        p.setBrush(QBrush(colour(spec)))
        p.drawPath(path)
    return _pixmap(draw)


# -- layers -------------------------------------------------------------------------------------
# Layer names are kept in English (marked for lupdate) and translated when shown, so
# `LayerModel.retranslate` can relabel the legend when the language changes.
_POINT_LABELS = {
    "LandMark": QT_TRANSLATE_NOOP("MapLayers", "LandMark"),
    "ChargePoint": QT_TRANSLATE_NOOP("MapLayers", "ChargePoint"),
    "HomePoint": QT_TRANSLATE_NOOP("MapLayers", "HomePoint"),
    "ReturnPoint": QT_TRANSLATE_NOOP("MapLayers", "ReturnPoint"),
    "other": QT_TRANSLATE_NOOP("MapLayers", "Other points"),
}
_AREA_LABELS = {
    "divide_area": QT_TRANSLATE_NOOP("MapLayers", "Work areas (divide)"),
    "traffic_area": QT_TRANSLATE_NOOP("MapLayers", "Traffic areas"),
    "resource_request_area": QT_TRANSLATE_NOOP("MapLayers", "Resource request areas"),
    "advanced_area": QT_TRANSLATE_NOOP("MapLayers", "Sensor override areas (advanced)"),
    "examine_area": QT_TRANSLATE_NOOP("MapLayers", "Maintenance areas (examine)"),
}


class LayerModel(QStandardItemModel):
    """The legend / layer-toggle tree.

    Signals:
        layer_toggled(str, bool): a row's key (a `kctool.ui.map.view.LAYER_KEYS` entry) and
            whether it is now checked.
    """

    layer_toggled = Signal(str, bool)

    def __init__(self, theme: style.Theme = style.DARK, parent=None) -> None:  # noqa: ANN001
        super().__init__(parent)
        self._theme = theme
        self._items: dict[str, QStandardItem] = {}
        self._labels: dict[str, str] = {}
        self._counts: dict[str, int] = {}
        self._build()
        self.itemChanged.connect(self.on_item_changed)

    def _row(self, parent: QStandardItem | QStandardItemModel, key: str, label: str,
             icon: QIcon | None = None) -> QStandardItem:
        item = QStandardItem(label)
        item.setCheckable(True)
        item.setCheckState(Qt.CheckState.Checked)
        item.setEditable(False)
        item.setData(key, KEY_ROLE)
        if icon is not None:
            item.setIcon(icon)
        parent.appendRow(item)
        self._items[key] = item
        self._labels[key] = label
        return item

    def _build(self) -> None:
        t = self._theme
        root = self.invisibleRootItem()
        pts = self._row(root, "points", QT_TRANSLATE_NOOP("MapLayers", "Points"),
                        symbol_icon("o", *style.POINT_STYLES["LandMark"][2:]))
        for cls in style.POINT_CLASS_ORDER:
            sym, _, fill, outline = style.POINT_STYLES[cls]
            self._row(pts, f"point:{cls}", _POINT_LABELS[cls], symbol_icon(sym, fill, outline))
        self._row(root, "labels", QT_TRANSLATE_NOOP("MapLayers", "Point labels"), text_icon(t.label))
        cur = self._row(root, "curves", QT_TRANSLATE_NOOP("MapLayers", "Paths"), line_icon(t.curve))
        self._row(cur, "curves:normal", QT_TRANSLATE_NOOP("MapLayers", "Drivable paths"), line_icon(t.curve))
        self._row(cur, "curves:forbidden", QT_TRANSLATE_NOOP("MapLayers", "Forbidden paths"),
                  line_icon(t.curve_forbidden, dashed=True))
        self._row(root, "arrows", QT_TRANSLATE_NOOP("MapLayers", "Direction arrows"), arrow_icon(t.arrow))
        areas = self._row(root, "areas", QT_TRANSLATE_NOOP("MapLayers", "Areas"),
                          area_icon(*style.AREA_STYLES["divide_area"]))
        for kind in style.AREA_ORDER:
            self._row(areas, f"area:{kind}", _AREA_LABELS[kind], area_icon(*style.AREA_STYLES[kind]))
        self._row(root, "vehicles", QT_TRANSLATE_NOOP("MapLayers", "Vehicles"),
                  arrow_icon(style.VEHICLE_COLOURS[0], with_body=True))
        self._row(root, "trail", QT_TRANSLATE_NOOP("MapLayers", "Trails (30 s)"), trail_icon(style.VEHICLE_COLOURS[0]))
        self._row(root, "route", QT_TRANSLATE_NOOP("MapLayers", "Active routes"),
                  line_icon(style.VEHICLE_COLOURS[0], width=3.0))
        self._row(root, "picks", QT_TRANSLATE_NOOP("MapLayers", "Picks (target, path, pose)"), flag_icon(style.TARGET))
        self.retranslate()

    def key_of(self, index: QModelIndex) -> str:
        return index.data(KEY_ROLE)

    def index_of(self, key: str) -> QModelIndex:
        return self._items[key].index()

    def is_checked(self, key: str) -> bool:
        return self._items[key].checkState() == Qt.CheckState.Checked

    def set_checked(self, key: str, checked: bool) -> None:
        self._items[key].setCheckState(Qt.CheckState.Checked if checked else Qt.CheckState.Unchecked)

    def keys(self) -> list[str]:
        return list(self._items)

    def set_counts(self, counts: dict[str, int]) -> None:
        """Counts shown after the labels (key → number); keys left out show none."""
        self._counts = dict(counts)
        self.retranslate()

    def retranslate(self) -> None:
        for key, item in self._items.items():
            text = _tr(self._labels[key])
            n = self._counts.get(key)
            item.setText(f"{text}  ({n})" if n is not None else text)

    def on_item_changed(self, item: QStandardItem) -> None:
        key = item.data(KEY_ROLE)
        if key:
            self.layer_toggled.emit(key, item.checkState() == Qt.CheckState.Checked)


# -- search -------------------------------------------------------------------------------------
def search_rows(site: SiteMap) -> list[tuple[int, str]]:
    """A `PointSearchModel`'s rows for `site`: (point id, "id  name")."""
    return [(p.id, f"{p.id}  {p.name}" if p.name else str(p.id)) for p in site.points]


class PointSearchModel(QAbstractListModel):
    """Points as "id  name" rows for a QCompleter (match contains, case-insensitive)."""

    def __init__(self, parent=None) -> None:  # noqa: ANN001
        super().__init__(parent)
        self._rows: list[tuple[int, str]] = []

    def set_site(self, site: SiteMap | None) -> None:
        self.set_rows([] if site is None else search_rows(site))

    def set_rows(self, rows: list[tuple[int, str]]) -> None:
        """(point id, "id  name") rows, as `kctool.ui.map.prepared.PreparedMap.search_rows`."""
        self.beginResetModel()
        self._rows = rows
        self.endResetModel()

    def rowCount(self, parent: QModelIndex = QModelIndex()) -> int:  # noqa: N802, B008
        return 0 if parent.isValid() else len(self._rows)

    def data(self, index: QModelIndex, role: int = Qt.ItemDataRole.DisplayRole):  # noqa: ANN201
        if not index.isValid():
            return None
        pid, text = self._rows[index.row()]
        if role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole):
            return text
        if role == Qt.ItemDataRole.UserRole:
            return pid
        return None
