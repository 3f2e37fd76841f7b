"""compass_gui: magnetic compass deviation work on ships.

``compass_gui.core`` computes (numpy only); ``compass_gui.cli`` is compass-cli;
the Qt application lives in ``compass_gui.ui`` and starts from ``compass_gui.app``.
"""

__version__ = "0.1.0"
