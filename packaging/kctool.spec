# PyInstaller spec: ONE folder with two executables sharing one _internal/ folder:
#   kctool      the GUI (windowed on Windows: no console window)
#   kctool-cli  the console: every CLI sub-command
# Build with `python packaging/build.py` (it writes the build info and runs the smoke test).
# Trims: Qt modules kctool does not use are excluded, so are Qt plugins for embedded displays,
# image formats it never reads and Qt's help translations; only the en and zh_CN Qt translations
# are kept; no UPX. Stripping happens in build.py (PyInstaller's own strip also strips numpy's
# bundled OpenBLAS, which then fails to load: "ELF load command address/offset not page-aligned").
import os
import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_data_files, copy_metadata

ROOT = Path(SPECPATH).resolve().parent
sys.path.insert(0, str(ROOT))  # kctool itself: its command modules and library list
WINDOWS = sys.platform == "win32"

# Qt for Python modules the app never imports (pyqtgraph tries QtSvg and QtTest and works without
# them; it imports QtOpenGL and QtOpenGLWidgets unconditionally, so those stay).
QT_EXCLUDES = [f"PySide6.{m}" for m in (
    "QtQml", "QtQuick", "QtQuickWidgets", "QtQuickControls2", "QtQuick3D",
    "QtSvg", "QtSvgWidgets", "QtTest", "QtPdf", "QtPdfWidgets", "QtMultimedia", "QtMultimediaWidgets",
    "QtSql", "QtXml", "QtConcurrent", "QtHelp", "QtDesigner", "QtUiTools", "QtPrintSupport", "QtDBus",
    "QtWebEngineCore", "QtWebEngineWidgets", "QtWebChannel", "QtWebSockets", "QtPositioning", "QtLocation",
    "QtBluetooth", "QtNfc", "QtSerialPort", "QtSensors", "QtCharts", "QtDataVisualization", "QtGraphs",
    "Qt3DCore", "Qt3DRender", "Qt3DInput", "Qt3DLogic", "Qt3DAnimation", "Qt3DExtras", "QtStateMachine",
    "QtScxml", "QtRemoteObjects", "QtTextToSpeech", "QtSpatialAudio", "QtHttpServer", "QtNetworkAuth",
)]
EXCLUDES = QT_EXCLUDES + [
    "tkinter", "pytest", "hypothesis", "_pytest", "IPython", "matplotlib", "scipy", "pandas", "PyQt5", "PyQt6",
    "PySide2", "pyqtgraph.opengl", "pyqtgraph.examples", "pyqtgraph.jupyter", "importlinter", "grimp",
    "lxml.objectify", "lxml.html", "lxml.isoschematron", "lxml.cssselect",  # kctool uses lxml.etree only
]

datas = collect_data_files("kctool", includes=["resources/**/*"], excludes=["**/*.ts", "**/__pycache__/**"])
build_info = os.environ.get("KCTOOL_BUILD_INFO")
if build_info:
    datas.append((build_info, "kctool/resources"))
from kctool.support.versions import BUNDLED  # noqa: E402 - the libraries About lists

for dist in ["kctool"] + [d for d, _label, _licence in BUNDLED]:
    try:
        datas += copy_metadata(dist)  # versions in --version, About and the support bundle
    except Exception:  # a library installed without metadata: its version shows as unknown
        pass

from kctool.cli import COMMAND_MODULES  # noqa: E402 - the sub-command modules, loaded by name at run time

HIDDEN = [m for m in COMMAND_MODULES if (ROOT / (m.replace(".", "/") + ".py")).is_file()] + ["kctool.ui.app"]

a = Analysis(
    [str(ROOT / "packaging" / "kctool_entry.py")],
    pathex=[str(ROOT)],
    datas=datas,
    hiddenimports=HIDDEN,
    excludes=EXCLUDES,
    noarchive=False,
)


# Qt plugins the workbench never loads (by folder, then by a part of the file name).
# platformthemes: the GTK/portal themes pull in GTK, cairo, pango … (Qt's own dialogs are used
# instead); tls: kctool speaks plain UDP only.
DROP_PLUGIN_FOLDERS = {"egldeviceintegrations", "generic", "networkinformation", "iconengines",
                       "wayland-graphics-integration-client", "xcbglintegrations", "platformthemes", "tls"}
DROP_PLUGINS = {"platforms": ("eglfs", "linuxfb", "minimalegl", "vkkhrdisplay", "vnc", "direct2d"),
                "imageformats": ("svg", "icns", "tga", "tiff", "wbmp", "webp", "pdf")}
DROP_LIBS = ("Qt6Svg", "Qt6EglFS", "Qt6EglFs", "Qt6Pdf", "Qt6Quick", "Qt6Qml")


def _keep(entry) -> bool:
    dest = entry[0].replace("\\", "/")
    name = dest.rsplit("/", 1)[-1]
    parts = dest.split("/")
    if "/translations/" in dest and dest.endswith(".qm"):  # Qt's own: en and zh_CN, not Qt Help's
        return name.endswith(("_zh_CN.qm", "_en.qm")) and not name.startswith("qt_help")
    if ".dist-info/" in dest:  # versions only: METADATA (licence files stay)
        return not ("/sboms/" in dest or name == "RECORD")
    if "plugins" in parts:
        folder = parts[parts.index("plugins") + 1] if parts.index("plugins") + 1 < len(parts) else ""
        if folder in DROP_PLUGIN_FOLDERS:
            return False
        if any(bit in name.lower() for bit in DROP_PLUGINS.get(folder, ())):
            return False
    return not any(bit in name for bit in DROP_LIBS)


a.datas = [d for d in a.datas if _keep(d)]
a.binaries = [b for b in a.binaries if _keep(b)]
pyz = PYZ(a.pure)

common = dict(exclude_binaries=True, bootloader_ignore_signals=False, strip=False, upx=False)
gui = EXE(pyz, a.scripts, [], name="kctool", console=not WINDOWS, **common)
cli = EXE(pyz, a.scripts, [], name="kctool-cli", console=True, **common)
coll = COLLECT(gui, cli, a.binaries, a.datas, strip=False, upx=False, name="kctool")
