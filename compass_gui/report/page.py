"""A printed page laid out in millimetres from the top left, and writing pages to PDF atomically."""

from __future__ import annotations

import functools
import importlib.util
import io
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import matplotlib
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.backend_bases import RendererBase
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle
from matplotlib.text import Text
from matplotlib.ticker import ScalarFormatter

from compass_gui.atomic_files import write_atomically
from compass_gui.core.i18n import decimal_separator

__all__ = [
    "PAPER_MM",
    "Page",
    "decimal_ticks",
    "figures_to_svg",
    "fit_size",
    "print_style",
    "text_width_mm",
    "wrap_mm",
    "write_pdf",
]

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


_MEASURE_SIZE = 100.0  # pt: widths are measured once at this size and scale with the size


@functools.lru_cache(maxsize=8)
def _measuring_font(weight: str) -> Any:
    """The page's font (DejaVu Sans) of ``weight``, an FT2Font of our own at 100 pt, 72 dpi."""
    from matplotlib.font_manager import findfont
    from matplotlib.ft2font import FT2Font

    font = FT2Font(findfont(FontProperties(family="DejaVu Sans", weight=weight)))
    font.set_size(_MEASURE_SIZE, 72)
    return font


_MEASURE_LOCK = threading.Lock()  # one font object measures: pages are drawn off the GUI thread


@functools.lru_cache(maxsize=8192)
def _width_pt_at_100(text: str, weight: str) -> float:
    from matplotlib.ft2font import LoadFlags

    with _MEASURE_LOCK:
        font = _measuring_font(weight)
        font.set_text(text, 0.0, flags=LoadFlags.NO_HINTING)  # as text_to_path measures
        width, _ = font.get_width_height()
    return float(width) / 64.0  # from subpixels


def text_width_mm(text: str, size: float, weight: str = "normal") -> float:
    """How wide ``text`` prints in the page's font (DejaVu Sans) at ``size`` pt, in mm.

    Each text is measured once per process (a card measures about eighty, and
    the same again for every card printed after it).
    """
    return _width_pt_at_100(text, weight) * size / _MEASURE_SIZE * MM_PER_INCH / 72.0


def fit_size(
    texts: Sequence[str],
    width_mm: float,
    size: float,
    weight: str = "normal",
    smallest: float = 5.5,
) -> float:
    """``size``, or the size just small enough for the widest of ``texts`` to fit ``width_mm``.

    A translation longer than the English it replaces shrinks rather than runs
    into its neighbour; the English, which fits, prints as it always did.
    """
    widest = max((text_width_mm(text, size, weight) for text in texts if text), default=0.0)
    if widest <= width_mm:
        return size
    return max(smallest, round(size * width_mm / widest - 0.05, 1))


def wrap_mm(text: str, width_mm: float, size: float, weight: str = "normal") -> list[str]:
    """``text`` in lines no wider than ``width_mm`` at ``size`` pt, as measured (words kept whole)."""
    if text_width_mm(text, size, weight) <= width_mm:
        return [text]
    lines: list[str] = []
    for word in text.split(" "):
        if lines and text_width_mm(f"{lines[-1]} {word}", size, weight) <= width_mm:
            lines[-1] += f" {word}"
        else:
            lines.append(word)
    return lines


class _DecimalFormatter(ScalarFormatter):
    """Axis numbers as matplotlib writes them, with the installed language's decimal separator."""

    def __call__(self, x: float, pos: int | None = None) -> str:
        return _decimal(super().__call__(x, pos))

    def get_offset(self) -> str:
        return _decimal(super().get_offset())


def _decimal(text: str) -> str:
    return text.replace(".", ",") if decimal_separator() == "," else text


def decimal_ticks(axes: Axes, *, x: bool = False) -> None:
    """The y axis's numbers (and the x axis's if ``x``) with the language's decimal comma."""
    axes.yaxis.set_major_formatter(_DecimalFormatter())
    if x:
        axes.xaxis.set_major_formatter(_DecimalFormatter())


_Item = tuple[float, float, str, FontProperties, tuple[float, float, float, float], str]


class _Texts(Artist):
    """A page's one-line texts as one artist: in a PDF, drawn as one ``Text`` each would be.

    A ``Text`` measures itself every time it is drawn — the font's height
    metrics and the extents of its line, whatever its alignment — and a card
    has nearly 300 of them. Written to a PDF, a text anchored on its baseline
    at its left end is handed to the renderer as it is, and a centred or
    right-aligned one is first moved by its width as the renderer measures it
    (once per string and font), which is what ``Text`` does: the strings,
    fonts, sizes, colours and positions in the PDF are the same. Any other
    renderer (the SVG of the print preview) gets real ``Text`` objects, made
    once, so it can anchor the texts itself.
    """

    zorder = 3  # where matplotlib draws a figure's texts: above its lines and boxes

    def __init__(self) -> None:
        super().__init__()
        self._items: list[_Item] = []
        self._texts: list[Text] | None = None

    def add(self, x: float, y: float, text: str, font: FontProperties, color: Any, ha: str) -> None:
        """``text`` with its baseline at (x, y) in figure coordinates; ``ha`` left, center, right."""
        if ha not in ("left", "center", "right"):
            raise ValueError(f"ha must be left, center or right, not {ha!r}")
        self._items.append((x, y, text, font, to_rgba(color), ha))
        self._texts = None
        self.stale = True

    def draw(self, renderer: RendererBase) -> None:
        if not self.get_visible() or not self._items:
            return
        if not _is_pdf(renderer):
            for artist in self._as_texts():
                artist.draw(renderer)
            return
        renderer.open_group("texts", self.get_gid())
        anchors = self.get_transform().transform([(item[0], item[1]) for item in self._items])
        widths: dict[tuple[str, FontProperties], float] = {}
        gc = renderer.new_gc()
        for (px, py), (_, _, text, font, color, ha) in zip(anchors, self._items, strict=True):
            if not text:
                continue  # as Text: nothing drawn
            if ha != "left":
                width = widths.get((text, font))
                if width is None:
                    width, _, _ = renderer.get_text_width_height_descent(text, font, ismath=False)
                    widths[(text, font)] = width
                px -= width / 2 if ha == "center" else width
            gc.set_foreground(color, isRGBA=True)
            renderer.draw_text(gc, px, py, text, font, 0.0, ismath=False)
        gc.restore()
        renderer.close_group("texts")

    def _as_texts(self) -> list[Text]:
        if self._texts is None:
            self._texts = []
            figure = self.get_figure(root=False)
            for x, y, text, font, color, ha in self._items:
                item = Text(x, y, text, color=color, fontproperties=font, ha=ha, va="baseline")
                item.set_parse_math(False)
                if figure is not None:
                    item.set_figure(figure)
                item.set_transform(self.get_transform())
                self._texts.append(item)
        return self._texts


def _is_pdf(renderer: RendererBase) -> bool:
    """Whether ``renderer`` writes a PDF (matplotlib's wraps it in a MixedModeRenderer)."""
    pdf = sys.modules.get("matplotlib.backends.backend_pdf")
    inner = getattr(renderer, "_renderer", renderer)
    return pdf is not None and isinstance(inner, pdf.RendererPdf)  # y upwards: no flip needed


class Page:
    """One sheet: ``text``, ``line``, ``box``, ``axes`` at (x, y) mm from the top left."""

    def __init__(self, paper: str = "A4") -> None:
        if paper not in PAPER_MM:
            raise ValueError(f"paper must be one of {', '.join(PAPER_MM)}, not {paper!r}")
        self.paper = paper
        self.width, self.height = PAPER_MM[paper]
        self.figure = Figure(figsize=(self.width / MM_PER_INCH, self.height / MM_PER_INCH))
        self.figure.patch.set_facecolor("white")
        self._texts = _Texts()
        self.figure.add_artist(self._texts)
        self._fonts: dict[tuple[float, str, tuple[str, ...]], FontProperties] = {}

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
        """``text`` at (x, y) mm, printed literally (no mathtext).

        One line on its baseline (the usual case) goes to the page's text layer;
        anything else (several lines, another anchor, other styles) is a ``Text``.
        """
        fx, fy = self._xy(x, y)
        # Names, notes and places come from files and users: "$", backslashes, "_", "^" are text,
        # never mathtext (which would render "MV $x$" as maths, or raise on a bad "$...$").
        style.setdefault("parse_math", False)
        simple = (
            va == "baseline"
            and ha in ("left", "center", "right")
            and isinstance(text, str)
            and "\n" not in text
            and style.get("parse_math") is False
            and set(style) <= {"color", "parse_math"}
        )
        if simple:
            color = style.get("color", matplotlib.rcParams["text.color"])
            self._texts.add(fx, fy, text, self._font(size, weight), color, ha)
        else:
            self.figure.text(fx, fy, text, fontsize=size, fontweight=weight, ha=ha, va=va, **style)

    def _font(self, size: float, weight: str) -> FontProperties:
        """The font a ``Text`` of this size and weight would get here (family from the style)."""
        key = (float(size), weight, tuple(matplotlib.rcParams["font.family"]))
        if key not in self._fonts:
            self._fonts[key] = FontProperties(size=size, weight=weight)
        return self._fonts[key]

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


_DEFER_LOCK = threading.Lock()


def _defer_font_subsetting() -> None:
    """Let ``fontTools.subset`` load when first used, not when matplotlib's PDF backend is imported.

    The backend imports it at the top (75–110 ms here, a tenth of a cold
    ``compass-cli card``) but uses it only to subset TrueType (Type 42) fonts;
    our PDFs embed Type 3 fonts, which it never touches. The standard
    library's lazy loader puts the module in place unexecuted; the first
    attribute anyone reads from it runs it, so a Type 42 PDF still works.
    """
    name = "fontTools.subset"
    with _DEFER_LOCK:  # pages are written off the GUI thread
        if name in sys.modules:
            return
        spec = importlib.util.find_spec(name)
        if spec is None or spec.loader is None:
            return  # not installed: let matplotlib say so as it would
        loader = importlib.util.LazyLoader(spec.loader)
        spec.loader = loader
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        loader.exec_module(module)
        setattr(sys.modules["fontTools"], "subset", module)  # noqa: B010  # as the import system would


def write_pdf(figures: Sequence[Figure], path: Path | str) -> None:
    """Write the pages to a PDF beside the target and move it into place: a failure leaves no half file."""
    _defer_font_subsetting()
    from matplotlib.backends.backend_pdf import PdfPages

    def write(temporary: Path) -> None:
        with print_style(), PdfPages(temporary, metadata={"Creator": "compass_gui"}) as pdf:
            for figure in figures:
                pdf.savefig(figure)

    write_atomically(path, write)


def figures_to_svg(figures: Sequence[Figure]) -> list[bytes]:
    """Each page as SVG, for Qt to paint on a printer or a preview (vector, text as text)."""
    pages = []
    with print_style():
        for figure in figures:
            buffer = io.BytesIO()
            figure.savefig(buffer, format="svg")
            pages.append(buffer.getvalue())
    return pages
