"""A painted hex dump: offsets, 16 bytes per row in two groups of 8, ASCII; header bytes tinted.

Painting is per visible row straight from the bytes (no item model, no per-byte widgets), so a
512-byte datagram repaints in well under a millisecond on every keystroke.
"""

from __future__ import annotations

from PySide6.QtCore import QPoint, QRect, QSize, Qt, Signal
from PySide6.QtGui import QColor, QFontDatabase, QMouseEvent, QPainter, QPaintEvent, QPalette
from PySide6.QtWidgets import QAbstractScrollArea, QWidget

BYTES_PER_ROW = 16
#: the view wraps to this many bytes a row where 16 do not fit its width
NARROW_BYTES_PER_ROW = 8
_OFFSET_CHARS = 6  # "0x01F0"
_GAP = 2  # characters between columns


class _ColumnHeader(QWidget):
    """The "00 01 … 0F" line above the dump (does not scroll)."""

    def __init__(self, view: "HexView") -> None:
        super().__init__(view)
        self._view = view

    def paintEvent(self, event: QPaintEvent) -> None:
        v = self._view
        p = QPainter(self)
        p.fillRect(self.rect(), v.palette().color(QPalette.ColorRole.Window))
        p.setFont(v.font())
        p.setPen(v.dim_colour)
        y = v.margin_y + v.ascent
        for i in range(v.per_row):
            p.drawText(QPoint(v.x_of_hex(i), y), f"{i:02X}")
        p.drawText(QPoint(v.x_of_ascii(0), y), "ASCII")
        p.end()


class HexView(QAbstractScrollArea):
    """The bytes of one datagram.

    Signals:
        byte_hovered(int): offset under the mouse pointer; -1 when it leaves the bytes.
        byte_clicked(int): offset of a clicked byte.
    """

    byte_hovered = Signal(int)
    byte_clicked = Signal(int)

    header_tint = QColor("#e8eef8")
    header_ink = QColor("#2b4c7e")
    hover_tint = QColor("#ffe9a8")
    error_tint = QColor("#ffd2d2")
    dim_colour = QColor("#8a8f98")

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._data = b""
        self._header_size = 0
        self._selection: tuple[int, int] | None = None
        self._hover: tuple[int, int] | None = None
        self._error: tuple[int, int] | None = None
        self._last_hover = -1
        self.per_row = BYTES_PER_ROW  # 16, or 8 where 16 do not fit (never a cut-off column)
        self._column_header = _ColumnHeader(self)
        font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
        font.setPointSizeF(9.0)
        self.setFont(font)
        self.viewport().setMouseTracking(True)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)
        self._update_metrics()

    # geometry ---------------------------------------------------------------------------------

    def _update_metrics(self) -> None:
        fm = self.fontMetrics()
        self.char_w = fm.horizontalAdvance("0")
        self.row_h = fm.height() + 3
        self.ascent = fm.ascent() + 1
        self.margin_x = 6
        self.margin_y = 2
        self.setViewportMargins(0, self.row_h + 2, 0, 0)
        self._layout_header()
        self._update_scrollbars()

    def _layout_header(self) -> None:
        r = self.contentsRect()
        self._column_header.setGeometry(QRect(r.left(), r.top(), r.width(), self.row_h + 2))

    def resizeEvent(self, event) -> None:
        super().resizeEvent(event)
        self._choose_per_row()
        self._layout_header()
        self._update_scrollbars()

    def _choose_per_row(self) -> None:
        need = self.margin_x * 2 + (_OFFSET_CHARS + _GAP * 2 + BYTES_PER_ROW * 4 + 1) * self.char_w
        per_row = BYTES_PER_ROW if self.viewport().width() >= need else NARROW_BYTES_PER_ROW
        if per_row != self.per_row:
            self.per_row = per_row
            self._column_header.update()
            self.viewport().update()

    def x_of_hex(self, col: int) -> int:
        chars = _OFFSET_CHARS + _GAP + col * 3 + (1 if col >= 8 and self.per_row > 8 else 0)
        return self.margin_x + chars * self.char_w - self.horizontalScrollBar().value()

    def x_of_ascii(self, col: int) -> int:
        chars = _OFFSET_CHARS + _GAP + self.per_row * 3 + 1 + _GAP + col
        return self.margin_x + chars * self.char_w - self.horizontalScrollBar().value()

    def content_width(self) -> int:
        return self.x_of_ascii(self.per_row) + self.horizontalScrollBar().value() + self.margin_x

    def rows(self) -> int:
        return max(1, -(-len(self._data) // self.per_row))

    def sizeHint(self) -> QSize:
        return QSize(self.content_width() + self.verticalScrollBar().sizeHint().width() + 4,
                     self.row_h * 10 + self.row_h + 8)

    #: rows the view keeps at least (a pane short of height, the task editor's, sets fewer)
    min_rows = 4

    def minimumSizeHint(self) -> QSize:
        # `min_rows` rows of bytes below the column header
        return QSize(self.content_width() // 2, self.row_h * (self.min_rows + 1) + 4)

    def _update_scrollbars(self) -> None:
        vis_rows = max(1, self.viewport().height() // self.row_h)
        vs = self.verticalScrollBar()
        vs.setRange(0, max(0, self.rows() - vis_rows + 1 if self.rows() > vis_rows else 0))
        vs.setPageStep(vis_rows)
        hs = self.horizontalScrollBar()
        hs.setRange(0, max(0, self.content_width() - self.viewport().width()))
        hs.setPageStep(self.viewport().width())

    def offset_at(self, pos: QPoint) -> int:
        row = pos.y() // self.row_h + self.verticalScrollBar().value()
        x = pos.x() + self.horizontalScrollBar().value() - self.margin_x
        col_chars = x / self.char_w
        hex_start = _OFFSET_CHARS + _GAP
        ascii_start = hex_start + self.per_row * 3 + 1 + _GAP
        col = -1
        if hex_start <= col_chars < hex_start + self.per_row * 3 + 1:
            c = col_chars - hex_start
            if c >= 8 * 3 and self.per_row > 8:
                c -= 1
            col = int(c // 3)
        elif ascii_start <= col_chars < ascii_start + self.per_row:
            col = int(col_chars - ascii_start)
        if col < 0 or col >= self.per_row:
            return -1
        off = row * self.per_row + col
        return off if 0 <= off < len(self._data) else -1

    # content ----------------------------------------------------------------------------------

    def data(self) -> bytes:
        return self._data

    def set_data(self, data: bytes, header_size: int = 0) -> None:
        self._data = bytes(data)
        self._header_size = header_size
        self._update_scrollbars()
        self.viewport().update()

    def set_selection(self, offset: int | None, size: int = 1, *, scroll: bool = True) -> None:
        self._selection = None if offset is None or size <= 0 else (offset, size)
        if scroll and self._selection:
            self.ensure_visible(offset)
        self.viewport().update()

    def selection(self) -> tuple[int, int] | None:
        return self._selection

    def set_hover(self, offset: int | None, size: int = 1) -> None:
        new = None if offset is None or size <= 0 else (offset, size)
        if new != self._hover:
            self._hover = new
            self.viewport().update()

    def set_error(self, offset: int | None, size: int = 1) -> None:
        self._error = None if offset is None else (offset, max(size, 1))
        self.viewport().update()

    def ensure_visible(self, offset: int) -> None:
        row = offset // self.per_row
        vs = self.verticalScrollBar()
        vis = max(1, self.viewport().height() // self.row_h)
        if row < vs.value():
            vs.setValue(row)
        elif row >= vs.value() + vis:
            vs.setValue(row - vis + 1)

    # events -----------------------------------------------------------------------------------

    def changeEvent(self, event) -> None:
        super().changeEvent(event)
        if event.type() == event.Type.FontChange:
            self._update_metrics()

    def scrollContentsBy(self, dx: int, dy: int) -> None:
        self.viewport().update()
        self._column_header.update()

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        off = self.offset_at(event.position().toPoint())
        if off != self._last_hover:
            self._last_hover = off
            self.byte_hovered.emit(off)

    def leaveEvent(self, event) -> None:
        if self._last_hover != -1:
            self._last_hover = -1
            self.byte_hovered.emit(-1)
        super().leaveEvent(event)

    def mousePressEvent(self, event: QMouseEvent) -> None:
        off = self.offset_at(event.position().toPoint())
        if off >= 0 and event.button() == Qt.MouseButton.LeftButton:
            self.byte_clicked.emit(off)

    @staticmethod
    def _in(r: tuple[int, int] | None, off: int) -> bool:
        return r is not None and r[0] <= off < r[0] + r[1]

    def paintEvent(self, event: QPaintEvent) -> None:
        p = QPainter(self.viewport())
        pal = self.palette()
        base = pal.color(QPalette.ColorRole.Base)
        text = pal.color(QPalette.ColorRole.Text)
        sel_bg = pal.color(QPalette.ColorRole.Highlight)
        sel_fg = pal.color(QPalette.ColorRole.HighlightedText)
        p.fillRect(self.viewport().rect(), base)
        p.setFont(self.font())
        first = self.verticalScrollBar().value()
        vis = self.viewport().height() // self.row_h + 2
        data, n, cw, rh = self._data, len(self._data), self.char_w, self.row_h
        for r in range(first, min(self.rows(), first + vis)):
            y = (r - first) * rh
            base_off = r * self.per_row
            p.setPen(self.dim_colour)
            p.drawText(QPoint(self.x_of_hex(0) - (_OFFSET_CHARS + _GAP) * cw, y + self.ascent),
                       f"0x{base_off:04X}")
            cells = []
            for c in range(self.per_row):
                off = base_off + c
                if off >= n:
                    break
                if self._in(self._selection, off):
                    cells.append((sel_bg, sel_fg, 1))
                elif self._in(self._hover, off):
                    cells.append((self.hover_tint, text, 2))
                elif self._in(self._error, off):
                    cells.append((self.error_tint, text, 3))
                elif off < self._header_size:
                    cells.append((self.header_tint, self.header_ink, 4))
                else:
                    cells.append((None, text, 0))
            for c, (bg, fg, kind) in enumerate(cells):
                b = data[base_off + c]
                hx, ax = self.x_of_hex(c), self.x_of_ascii(c)
                if bg is not None:
                    # a run of the same tint also covers the gaps between its bytes
                    joined = c + 1 < len(cells) and cells[c + 1][2] == kind
                    right = self.x_of_hex(c + 1) - 1 if joined else hx + 2 * cw + 1
                    p.fillRect(QRect(hx - 1, y, right - hx + 1, rh - 1), bg)
                    p.fillRect(QRect(ax, y, cw, rh - 1), bg)
                p.setPen(fg)
                p.drawText(QPoint(hx, y + self.ascent), f"{b:02X}")
                p.drawText(QPoint(ax, y + self.ascent), chr(b) if 0x20 <= b < 0x7F else "·")
        p.end()
