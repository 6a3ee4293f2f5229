"""Fixtures for the map canvas tests: a shown MapView / MapPanel with a private QSettings."""

from __future__ import annotations

from pathlib import Path

import pytest
from mapcanvas_helpers import WAREHOUSE, FakeClock
from PySide6.QtCore import QSettings


@pytest.fixture
def clock() -> FakeClock:
    return FakeClock()


@pytest.fixture
def qsettings(tmp_path: Path) -> QSettings:
    return QSettings(str(tmp_path / "kctool.ini"), QSettings.Format.IniFormat)


@pytest.fixture
def view(qtbot, clock):  # noqa: ANN001, ANN201
    from kctool.ui.map.view import MapView

    v = MapView(clock=clock)
    qtbot.addWidget(v)
    v.resize(900, 650)
    v.show()
    qtbot.waitExposed(v)
    return v


@pytest.fixture
def warehouse_view(view):  # noqa: ANN001, ANN201
    view.load_map(WAREHOUSE)
    view.fit_to_map()
    return view


@pytest.fixture
def panel(qtbot, qsettings, clock):  # noqa: ANN001, ANN201
    from kctool.ui.map.dock import MapPanel

    p = MapPanel(qsettings=qsettings, clock=clock)
    qtbot.addWidget(p)
    p.resize(1100, 700)
    p.show()
    qtbot.waitExposed(p)
    return p
