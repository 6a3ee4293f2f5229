"""Bundled data files (demo maps, variable tables, translations) and where to find them.

The data lives inside this package (``kctool/resources/<kind>/``) and is located with
``importlib.resources``, so a wheel installed anywhere, an editable checkout and a frozen
(PyInstaller) build all find it the same way. ``KCTOOL_RESOURCES`` may point elsewhere (a
folder with the same layout), e.g. to try a new translation without reinstalling.

Demo maps are addressed by resource name: ``demo:warehouse`` is
``maps/demo-warehouse.xmap`` (see :func:`demo_map_path`).
"""

from __future__ import annotations

import os
from importlib import resources as _ilr
from pathlib import Path

DEMO_SCHEME = "demo:"


def resources_dir() -> Path:
    env = os.environ.get("KCTOOL_RESOURCES")
    if env:
        return Path(env)
    # A package installed from a wheel, an editable install and a PyInstaller folder all
    # unpack to real files, so the traversable is a concrete path.
    return Path(str(_ilr.files(__name__)))


def resource_path(*parts: str) -> Path:
    return resources_dir().joinpath(*parts)


def demo_map_names() -> list[str]:
    """Names of the bundled demo maps (``warehouse``, ``qr``, …), sorted."""
    folder = resource_path("maps")
    return sorted(p.stem[len("demo-"):] for p in folder.glob("demo-*.xmap"))


def demo_map_path(name: str) -> Path:
    """The bundled demo map called ``name`` (``warehouse`` or ``demo:warehouse``).

    Raises ``KeyError`` naming the known demo maps when there is none of that name."""
    bare = name[len(DEMO_SCHEME):] if name.startswith(DEMO_SCHEME) else name
    path = resource_path("maps", f"demo-{bare}.xmap")
    if not bare or "/" in bare or "\\" in bare or not path.is_file():
        known = ", ".join(DEMO_SCHEME + n for n in demo_map_names()) or "none"
        raise KeyError(f"no bundled demo map {name!r} (known: {known})")
    return path


def resolve_map_argument(text: str) -> Path:
    """A map argument as typed on the command line: ``demo:NAME`` or a file path."""
    if text.startswith(DEMO_SCHEME):
        return demo_map_path(text)
    return Path(text)
