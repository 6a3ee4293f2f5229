"""The application's look: Fusion with a light palette and a few named widgets styled.

Widgets only set object names ("stopButton", "dimLabel" …); the looks live here, once.
"""

from __future__ import annotations

from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication, QStyleFactory

STYLESHEET = """
QPushButton#stopButton {
    background: #d32f2f; color: white; font-weight: 700; font-size: 15px; letter-spacing: 1px;
    border: 1px solid #9a0007; border-radius: 5px; padding: 6px 22px; margin: 3px 6px;
}
QPushButton#stopButton:hover { background: #e53935; }
QPushButton#stopButton:pressed { background: #9a0007; }
QPushButton#sendButton {
    background: #1565c0; color: white; font-weight: 600; border: 1px solid #0d47a1;
    border-radius: 4px; padding: 5px 18px;
}
QPushButton#sendButton:hover { background: #1976d2; }
QPushButton#sendButton:disabled { background: #b0bec5; border-color: #90a4ae; color: #eceff1; }
QLabel#commandTitle { font-size: 16px; font-weight: 600; }
QLabel#panelTitle { font-weight: 600; }
QLabel#dimLabel { color: #6b7280; }
QLabel#errorLabel { color: #b71c1c; }
QFrame#sendBar { background: #f3f5f8; border-top: 1px solid #d9dee5; }
QFrame#separator { color: #d9dee5; }
QWidget#formCanvas { background: palette(base); }
QFrame#noticeBar { border-top: 1px solid #d9dee5; }
QFrame#noticeBar[kind="warning"] { background: #fff8e1; }
QFrame#noticeBar[kind="error"] { background: #ffebee; }
QFrame#noticeBar[kind="info"] { background: #e3f2fd; }
QLabel#replyBanner { border-radius: 4px; padding: 6px 10px; background: #eef1f5; }
QLabel#replyBanner[state="ok"] { background: #e8f5e9; border: 1px solid #a5d6a7; }
QLabel#replyBanner[state="bad"] { background: #ffebee; border: 1px solid #ef9a9a; }
QLabel#replyBanner[state="timeout"] { background: #fff3e0; border: 1px solid #ffcc80; }
QLabel#replyBanner[state="error"] { background: #ffebee; border: 1px solid #ef9a9a; }
QLabel#replyBanner[state="sending"] { background: #e3f2fd; border: 1px solid #90caf9; }
QGroupBox { font-weight: 600; border: 1px solid #d9dee5; border-radius: 5px; margin-top: 10px; padding-top: 6px; }
QGroupBox::title { subcontrol-origin: margin; left: 8px; padding: 0 4px; }
QGroupBox QLabel, QGroupBox QCheckBox, QGroupBox QTableView, QGroupBox QToolButton, QGroupBox QComboBox,
QGroupBox QLineEdit, QGroupBox QAbstractSpinBox { font-weight: normal; }
QGroupBox#detailBox { background: #fafbfc; }
QGroupBox[untitled="true"] { border: none; margin-top: 0; padding-top: 0; }
QToolBar#top_toolbar { spacing: 6px; padding: 2px 4px; border-bottom: 1px solid #d9dee5; }
QDockWidget::title { padding: 4px 6px; background: #eef1f5; }
"""


def apply_style(app: QApplication) -> None:
    fusion = QStyleFactory.create("Fusion")
    if fusion is not None:
        app.setStyle(fusion)
    pal = app.palette()
    pal.setColor(QPalette.ColorRole.Window, QColor("#f6f7f9"))
    pal.setColor(QPalette.ColorRole.Base, QColor("#ffffff"))
    pal.setColor(QPalette.ColorRole.AlternateBase, QColor("#f4f6f9"))
    pal.setColor(QPalette.ColorRole.Highlight, QColor("#1e6fd9"))
    pal.setColor(QPalette.ColorRole.HighlightedText, QColor("#ffffff"))
    pal.setColor(QPalette.ColorRole.ToolTipBase, QColor("#ffffe8"))
    pal.setColor(QPalette.ColorRole.ToolTipText, QColor("#202020"))
    app.setPalette(pal)
    app.setStyleSheet(STYLESHEET)
