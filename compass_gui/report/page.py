"""A printed page laid out in millimetres from the top left, and writing pages to PDF atomically."""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import matplotlib
from matplotlib.axes import Axes
from matplotlib.backends.backend_pdf import PdfPages
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

__all__ = ["PAPER_MM", "Page", "figures_to_svg", "print_style", "write_pdf"]

MM_PER_INCH = 25.4
PAPER_MM = {"A4": (210.0, 297.0), "Letter": (215.9, 279.4)}
_STYLE: dict[str, Any] = {
    "pdf.fonttype": 3,  # the text stays text (searchable); 42 (TrueType) costs 0.5 s of subsetting
    "svg.fonttype": "none",
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.linewidth": 0.6,
    "lines.linewidth": 1.0,
    "text.color": "black",
    "axes.edgecolor": "black",
    "axes.labelcolor": "black",
    "xtick.color": "black",
    "ytick.color": "black",
    "pdf.compression": 6,
}


@contextmanager
def print_style() -> Iterator[None]:
    """Black on white, fonts that travel, whatever the user's matplotlib settings."""
    with matplotlib.rc_context(_STYLE):  # type: ignore[arg-type]  # the stubs list every rc key as a Literal
        yield


class Page:
    """One sheet: ``text``, ``line``, ``box``, ``axes`` at (x, y) mm from the top left."""

    def __init__(self, paper: str = "A4") -> None:
        if paper not in PAPER_MM:
            raise ValueError(f"paper must be one of {', '.join(PAPER_MM)}, not {paper!r}")
        self.paper = paper
        self.width, self.height = PAPER_MM[paper]
        self.figure = Figure(figsize=(self.width / MM_PER_INCH, self.height / MM_PER_INCH))
        self.figure.patch.set_facecolor("white")

    def _xy(self, x: float, y: float) -> tuple[float, float]:
        return x / self.width, 1.0 - y / self.height

    def text(
        self,
        x: float,
        y: float,
        text: str,
        *,
        size: float = 9,
        weight: str = "normal",
        ha: str = "left",
        va: str = "baseline",
        **style: Any,
    ) -> None:
        """``text`` at (x, y) mm, printed literally (no mathtext)."""
        fx, fy = self._xy(x, y)
        # Names, notes and places come from files and users: "$", backslashes, "_", "^" are text,
        # never mathtext (which would render "MV $x$" as maths, or raise on a bad "$...$").
        style.setdefault("parse_math", False)
        self.figure.text(fx, fy, text, fontsize=size, fontweight=weight, ha=ha, va=va, **style)

    def line(
        self, x0: float, y0: float, x1: float, y1: float, width: float = 0.5, **style: Any
    ) -> None:
        (a, b), (c, d) = self._xy(x0, y0), self._xy(x1, y1)
        self.figure.add_artist(
            Line2D(
                [a, c],
                [b, d],
                transform=self.figure.transFigure,
                linewidth=width,
                color=style.pop("color", "black"),
                **style,
            )
        )

    def box(
        self, x: float, y: float, w: float, h: float, width: float = 0.6, fill: str | None = None
    ) -> None:
        fx, fy = self._xy(x, y + h)
        self.figure.add_artist(
            Rectangle(
                (fx, fy),
                w / self.width,
                h / self.height,
                transform=self.figure.transFigure,
                fill=fill is not None,
                facecolor=fill or "none",
                edgecolor="black",
                linewidth=width,
            )
        )

    def axes(self, x: float, y: float, w: float, h: float) -> Axes:
        fx, fy = self._xy(x, y + h)
        return self.figure.add_axes((fx, fy, w / self.width, h / self.height))


def write_pdf(figures: Sequence[Figure], path: Path | str) -> None:
    """Write the pages to a PDF beside the target and move it into place: a failure leaves no half file."""
    target = Path(path)
    handle, temporary = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=".tmp", dir=target.parent
    )
    os.close(handle)
    try:
        with print_style(), PdfPages(temporary, metadata={"Creator": "compass_gui"}) as pdf:
            for figure in figures:
                pdf.savefig(figure)
        os.replace(temporary, target)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def figures_to_svg(figures: Sequence[Figure]) -> list[bytes]:
    """Each page as SVG, for Qt to paint on a printer or a preview (vector, text as text)."""
    pages = []
    with print_style():
        for figure in figures:
            buffer = io.BytesIO()
            figure.savefig(buffer, format="svg")
            pages.append(buffer.getvalue())
    return pages
