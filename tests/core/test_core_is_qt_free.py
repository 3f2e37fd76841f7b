"""The core imports numpy and the standard library only: proved with Qt made unimportable."""

from __future__ import annotations

import subprocess
import sys
import textwrap


def test_core_imports_and_computes_with_qt_and_plotting_blocked() -> None:
    script = textwrap.dedent(
        """
        import importlib, pkgutil, sys

        BLOCKED = {"PySide6", "shiboken6", "PyQt5", "PyQt6", "matplotlib", "pyqtgraph"}

        class Block:
            def find_spec(self, name, path=None, target=None):
                if name.split(".")[0] in BLOCKED:
                    raise ImportError(f"{name} is blocked in this test")
                return None

        sys.meta_path.insert(0, Block())
        import compass_gui.core as core
        for info in pkgutil.iter_modules(core.__path__):
            importlib.import_module(f"compass_gui.core.{info.name}")
        model = core.DeviationModel(core.ExactCoefficients.from_degrees(B=2.0))
        assert len(model.table_by_compass(core.table_headings(15))) == 24
        third_party = {m.split(".")[0] for m in sys.modules} - set(sys.stdlib_module_names) - {"__main__"}
        print(sorted(third_party))
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0, done.stderr
    assert eval(done.stdout) == ["compass_gui", "numpy"]
