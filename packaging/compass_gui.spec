# PyInstaller spec: one folder, two executables (compass-gui and compass-cli) sharing it.
#
# Build from the project's folder (packaging/build does this and smoke-tests the result):
#
#     uv run --with pyinstaller pyinstaller packaging/compass_gui.spec --noconfirm \
#         --distpath build/dist --workpath build/work
#
# The result is build/dist/compass-gui/ with compass-gui, compass-cli and _internal/.
# -*- mode: python ; coding: utf-8 -*-

import re
import shutil
import subprocess
import sys
from pathlib import Path

from PyInstaller.config import CONF
from PyInstaller.utils.hooks import collect_data_files

ROOT = Path(SPECPATH).resolve().parent  # noqa: F821 - SPECPATH is given by PyInstaller
PACKAGING = ROOT / "packaging"
ICON_DIR = PACKAGING / "icon"

# -- data ------------------------------------------------------------------
# The manual in every language and the translations (read with importlib.resources and
# QTranslator from the package's folder), the icons, and pygeomag's coefficient files
# (opened by path beside its modules). matplotlib's mpl-data is collected by
# PyInstaller's own matplotlib hook; named here as well so the spec says it.
DATAS = (
    collect_data_files(
        "compass_gui",
        includes=["resources/manual/**/*", "resources/icons/*", "resources/i18n/*.qm"],
    )
    + collect_data_files("pygeomag", includes=["wmm/*.COF"])
    + collect_data_files("matplotlib", subdir="mpl-data")
)

# -- modules loaded by name ---------------------------------------------------
HIDDEN_MPL = [
    "matplotlib.backends.backend_pdf",
    "matplotlib.backends.backend_svg",
    "matplotlib.backends.backend_agg",
    "fontTools.subset",  # loaded lazily by compass_gui.report.page (importlib.util.find_spec)
]
HIDDEN_GUI = HIDDEN_MPL + [
    "PySide6.QtSvg",
    "PySide6.QtPrintSupport",
    "PySide6.QtNetwork",  # the NMEA feed over UDP, imported when the feed is switched on
    "PySide6.QtOpenGL",  # pyqtgraph imports these two by name
    "PySide6.QtOpenGLWidgets",
    "pynmeagps",
    "serial",
    "serial.tools.list_ports",
]
HOOKSCONFIG = {"matplotlib": {"backends": ["pdf", "svg", "agg"]}}

# -- what the program does not use ----------------------------------------------
# Kept: QtCore, QtGui, QtWidgets, QtNetwork, QtPrintSupport, QtSvg, QtOpenGL, QtOpenGLWidgets.
QT_UNUSED = [
    "QtWebEngine", "QtWebEngineCore", "QtWebEngineWidgets", "QtWebEngineQuick",
    "QtWebChannel", "QtWebSockets", "QtWebView", "QtHttpServer",
    "Qt3DCore", "Qt3DRender", "Qt3DInput", "Qt3DLogic", "Qt3DAnimation", "Qt3DExtras",
    "QtQuick", "QtQuick3D", "QtQuickControls2", "QtQuickWidgets", "QtQuickTest",
    "QtQml", "QtQmlFeatures", "QtLabsStyleKit",
    "QtMultimedia", "QtMultimediaWidgets", "QtSpatialAudio", "QtTextToSpeech",
    "QtCharts", "QtDataVisualization", "QtGraphs", "QtGraphsWidgets",
    "QtBluetooth", "QtNfc", "QtPositioning", "QtLocation", "QtSensors",
    "QtSerialPort", "QtSerialBus", "QtRemoteObjects", "QtScxml", "QtStateMachine",
    "QtSql", "QtTest", "QtDesigner", "QtUiTools", "QtHelp", "QtXml",
    "QtConcurrent", "QtDBus", "QtPdf", "QtPdfWidgets", "QtSvgWidgets",
    "QtNetworkAuth", "QtAxContainer",
]
EXCLUDES = [f"PySide6.{name}" for name in QT_UNUSED] + [
    "tkinter", "_tkinter",
    "matplotlib.backends.backend_tkagg", "matplotlib.backends.backend_tkcairo",
    "matplotlib.backends.backend_gtk3agg", "matplotlib.backends.backend_gtk4agg",
    "matplotlib.backends.backend_wxagg", "matplotlib.backends.backend_webagg",
    "IPython", "jedi", "pytest", "hypothesis", "mypy", "PyQt5", "PyQt6", "PySide2",
]
# Qt plugins and the libraries they drag in that the program does not use. The
# GTK3 platform theme links the build host's GTK (and pango, cairo, atk…);
# Fusion is the style in use, and the xdg-desktop-portal theme stays.
UNUSED_FILES = (
    # the theme plugin and what it links; pango, cairo and their kin serve nothing else here
    # (Qt has its own HarfBuzz; Pillow's libraries carry a hash in their names and stay)
    "libqgtk3.so",
    "libgtk-3.so", "libgdk-3.so", "libatk-1.0.so", "libatk-bridge-2.0.so", "libatspi.so",
    "libpangocairo-1.0.so", "libcairo-gobject.so", "libgdk_pixbuf-2.0.so",
    "libcairo.so", "libpango-1.0.so", "libpangoft2-1.0.so", "libharfbuzz.so", "libpixman-1.so",
    "libthai.so", "libdatrie.so", "libfribidi.so", "libgraphite2.so",
)
UNUSED_DIRS = ("/qmltooling/", "/sqldrivers/", "/designer/", "/wayland-graphics-integration-server/")

# PyInstaller's own matplotlib run-time hook sets a new temporary MPLCONFIGDIR on every
# start; ours (packaging/rthook_mplconfig.py) sets a persistent one instead.
DROPPED_RTHOOKS = {"pyi_rth_mplconfig"}


def _wanted(entry):
    dest = "/" + entry[0].replace("\\", "/")
    name = dest.rsplit("/", 1)[1]
    return not (name.startswith(UNUSED_FILES) or any(part in dest for part in UNUSED_DIRS))


def analysis(script, hidden):
    a = Analysis(  # noqa: F821 - given by PyInstaller
        [str(PACKAGING / "launchers" / script)],
        pathex=[str(ROOT)],
        binaries=[],
        datas=DATAS,
        hiddenimports=hidden,
        hookspath=[],
        hooksconfig=HOOKSCONFIG,
        runtime_hooks=[str(PACKAGING / "rthook_mplconfig.py")],
        excludes=EXCLUDES,
        noarchive=False,
        optimize=0,  # keep asserts and docstrings: the same bytecode as the virtual environment runs
    )
    a.binaries = [entry for entry in a.binaries if _wanted(entry)]
    a.datas = [entry for entry in a.datas if _wanted(entry)]
    a.scripts = [entry for entry in a.scripts if entry[0] not in DROPPED_RTHOOKS]
    return a


gui = analysis("compass_gui_main.py", HIDDEN_GUI)
cli = analysis("compass_cli_main.py", HIDDEN_MPL)

if sys.platform == "win32":
    ICON = str(ICON_DIR / "compass-gui.ico")
elif sys.platform == "darwin":
    ICON = None  # an .icns is not made yet
else:
    ICON = None  # Linux: the desktop entry names the icon (packaging/compass-gui.desktop)


# Linux: strip the debug symbols of what carries them (libpython from a self-built Python is
# 23 MB with them, 6 MB without; kiwisolver's and fontTools' compiled modules shrink tenfold).
# Not PyInstaller's strip=True: it strips everything, and a library that auditwheel patched
# (numpy's OpenBLAS, Pillow's libraries, modules with an $ORIGIN RPATH) no longer loads after it
# ("ELF load command address/offset not page-aligned"). Copies are stripped, never the venv.
def _strip_debug(toc, folder):
    if not sys.platform.startswith("linux") or not shutil.which("strip"):
        return toc
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for dest, src, kind in toc:
        name = Path(dest).name
        patched = re.search(r"-[0-9a-f]{8}\.so", name) or ".libs/" in src.replace("\\", "/")
        if kind in ("BINARY", "EXTENSION") and not patched and ".so" in name:
            dynamic = subprocess.run(["readelf", "-dS", src], capture_output=True, text=True).stdout
            if ".debug_info" in dynamic and "$ORIGIN" not in dynamic:  # $ORIGIN: auditwheel's
                copy = folder / dest.replace("/", "__")
                if not copy.exists() or copy.stat().st_mtime < Path(src).stat().st_mtime:
                    shutil.copy2(src, copy)
                    subprocess.run(["strip", "--strip-debug", str(copy)], check=True)
                src = str(copy)
        out.append((dest, src, kind))
    return out


STRIPPED = Path(CONF["workpath"]) / "stripped"
gui.binaries = _strip_debug(gui.binaries, STRIPPED)
cli.binaries = _strip_debug(cli.binaries, STRIPPED)


def executable(a, name, console):
    return EXE(  # noqa: F821
        PYZ(a.pure),  # noqa: F821
        a.scripts,
        [],
        exclude_binaries=True,
        name=name,
        debug=False,
        bootloader_ignore_signals=False,
        strip=False,
        upx=False,
        console=console,
        icon=ICON if ICON and Path(ICON).exists() else None,
    )


gui_exe = executable(gui, "compass-gui", console=False)
cli_exe = executable(cli, "compass-cli", console=True)

folder = COLLECT(  # noqa: F821
    gui_exe,
    gui.binaries,
    gui.datas,
    cli_exe,
    cli.binaries,
    cli.datas,
    strip=False,
    upx=False,
    name="compass-gui",
)

if sys.platform == "darwin":  # an application bundle around the folder (not built here: Linux)
    BUNDLE(  # noqa: F821
        folder,
        name="compass-gui.app",
        icon=None,  # no .icns yet: make one from packaging/icon/*.png with iconutil
        bundle_identifier="org.compass-gui.compass-gui",
        info_plist={"NSHighResolutionCapable": True},
    )
