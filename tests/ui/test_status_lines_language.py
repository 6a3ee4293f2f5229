"""Status-bar lines the docks write (checklist dock, plot dock, task presets) are kept as records:
after a language switch they are shown again in the new language for the time they have left,
not cleared (issue 13 §7)."""

from __future__ import annotations

from apphelpers import docks_of

from kctool.ui import i18n


def test_checklist_and_plot_dock_lines_follow_a_language_switch(qtbot, laptop_app):
    window, controller = laptop_app
    docks = docks_of(controller)
    bar = window.statusBar()

    assert not docks.checklists.append_preset(None)  # no checklist open: the dock says so
    assert bar.currentMessage() == "Open a checklist first (Checklists ▸ Open…)"
    i18n.set_language("zh")
    zh = bar.currentMessage()
    assert zh and "Open a checklist" not in zh and "检查单" in zh, zh
    i18n.set_language("en")
    assert bar.currentMessage() == "Open a checklist first (Checklists ▸ Open…)"

    docks.live.plots.save_preset("lift check")
    assert bar.currentMessage() == "Plot preset “lift check” saved"
    i18n.set_language("zh")
    assert bar.currentMessage() == "曲线预设“lift check”已保存"
    i18n.set_language("en")
    assert bar.currentMessage() == "Plot preset “lift check” saved"

