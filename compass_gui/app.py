"""compass-gui: the desktop application's entry point."""

from __future__ import annotations

import sys


def main() -> int:
    print("compass-gui: the application window is not built yet; use compass-cli", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
