"""FittingLabel: the longest text that fits its width, never a cut one; the whole in its tooltip."""

from __future__ import annotations

from PySide6.QtWidgets import QHBoxLayout, QPushButton, QWidget

from kctool.ui.fitting_label import FittingLabel


def test_it_picks_the_longest_text_that_fits_as_the_width_changes(qtbot):
    box = QWidget()
    lay = QHBoxLayout(box)
    lay.addWidget(QPushButton("Add"))
    label = FittingLabel()
    lay.addWidget(label, 1)
    qtbot.addWidget(box)
    texts = ("0 of up to 8 · forbidden_count = 0", "0 of up to 8", "0")
    label.set_texts(*texts)
    fm = label.fontMetrics()
    for width, want in ((900, texts[0]), (fm.horizontalAdvance(texts[1]) + 140, texts[1]), (110, texts[2])):
        box.resize(width, 40)
        box.show()
        qtbot.waitUntil(lambda w=want: label.text() == w, timeout=2000)
        assert fm.horizontalAdvance(label.text()) <= label.contentsRect().width() or label.text() == texts[-1]
    assert label.toolTip() == texts[0]
    label.set_texts("a", "b", tooltip="why")
    assert label.toolTip() == "why" and label.texts() == ("a", "b")


def test_a_table_of_the_0x16_form_names_its_count_without_cutting_it(qtbot, window):
    window.select_command(0x16)
    table = window.workbench.form.table("forbidden_paths")
    window.resize(1280, 720)
    window.show()
    label = table.count_label
    qtbot.waitUntil(lambda: label.isVisible() and label.width() > 10, timeout=3000)
    assert label.text() in label.texts()
    assert label.fontMetrics().horizontalAdvance(label.text()) <= label.contentsRect().width()
    assert "forbidden_count = 0" in label.toolTip()
