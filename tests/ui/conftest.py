"""GUI test fixtures: a main window on throw-away settings and preset folders, English first."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QCoreApplication, QEvent

from kctool.presets import PresetStore
from kctool.ui import gc_guard, i18n
from kctool.ui.settings import Settings


def pytest_collection_modifyitems(items):
    # the offscreen platform plugin warns that it cannot propagate size hints; harmless
    for item in items:
        if "tests/ui" in str(item.fspath).replace("\\", "/"):
            item.add_marker(pytest.mark.qt_log_ignore("propagateSizeHints"))


@pytest.fixture
def ini_path(tmp_path):
    return tmp_path / "kctool.ini"


@pytest.fixture
def settings(ini_path):
    return Settings(path=ini_path)


@pytest.fixture
def store(tmp_path):
    return PresetStore(tmp_path / "presets")


@pytest.fixture(scope="session", autouse=True)
def styled(qapp):
    from kctool.ui.style import apply_style

    apply_style(qapp)  # once: a style sheet re-polishes every widget alive
    gc_guard.install(qapp)  # as the application does: no Qt object is collected off the GUI thread


@pytest.fixture(autouse=True)
def english(qapp):
    i18n.set_language("en")
    yield
    i18n.set_language("en")


@pytest.fixture
def make_window(qtbot, settings, store):
    from kctool.ui.main_window import MainWindow

    made = []

    def make(settings_=None, store_=None):
        w = MainWindow(settings_ or settings, store_ or store)
        qtbot.addWidget(w)
        w.show()
        qtbot.waitExposed(w)
        made.append(w)
        return w

    yield make
    for w in made:  # delete now, so later tests do not drive leftover windows
        w.close()
        w.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


@pytest.fixture
def window(make_window):
    return make_window()


@pytest.fixture
def laptop_app(qtbot, settings, store):
    """The assembled application (all docks) in a 1280×720 window: (window, controller)."""
    from apphelpers import app_window_factory

    make, cleanup = app_window_factory(qtbot, settings, store, docks=True)
    window, controller = make()
    window.resize(1280, 720)
    yield window, controller
    cleanup()
