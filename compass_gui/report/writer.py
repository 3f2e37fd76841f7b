"""Text that flows over as many pages as it needs: headings, paragraphs, tables, figures.

A small layout engine on :class:`Page`: each block is placed below the last;
a block that does not fit starts a new page, and a long table carries on
over pages with its header repeated. Pages are numbered at the end.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from compass_gui.core.i18n import format_text, translate
from compass_gui.report.page import Page, fit_size, text_width_mm, wrap_mm

__all__ = ["ReportWriter"]

_CHAR_MM = 0.52 * 0.3528  # mean width of a DejaVu Sans character per point of size, in mm


class ReportWriter:
    """Lays out a report on pages of ``paper`` (create it inside :func:`print_style`)."""

    def __init__(self, paper: str = "A4", *, header: str = "", margin: float = 15.0) -> None:
        self.paper = paper
        self.header = header
        self.margin = margin
        self.pages: list[Page] = []
        self.y = 0.0
        self.new_page()

    @property
    def page(self) -> Page:
        return self.pages[-1]

    @property
    def width(self) -> float:
        return self.page.width - 2 * self.margin

    @property
    def bottom(self) -> float:
        return self.page.height - self.margin - 6.0

    def new_page(self) -> None:
        self.pages.append(Page(self.paper))
        self.y = self.margin
        if self.header:
            self.page.text(self.margin, self.y, self.header, size=7, color="0.35")
            self.page.line(
                self.margin, self.y + 1.5, self.page.width - self.margin, self.y + 1.5, 0.4
            )
            self.y += 7.0

    def _room(self, height: float) -> None:
        if self.y + height > self.bottom:
            self.new_page()

    def space(self, height: float = 3.0) -> None:
        self.y += height

    def heading(self, text: str, size: float = 12.0) -> None:
        self._room(size * 0.35 + 12.0)  # never a heading alone at the foot of a page
        self.y += size * 0.3528 + 2.0
        shrunk = fit_size([text], self.width, size, "bold", smallest=min(size, 9.0))
        self.page.text(self.margin, self.y, text, size=shrunk, weight="bold")
        self.y += 3.0

    def paragraph(self, text: str, size: float = 9.0, **style: object) -> None:
        chars = max(20, int(self.width / (_CHAR_MM * size)))
        lines = textwrap.wrap(text, chars) or [""]
        weight = str(style.get("weight", "normal"))
        if any(text_width_mm(line, size, weight) > self.width + 2.0 for line in lines):
            lines = wrap_mm(text, self.width, size, weight)  # wide letters (a translation)
        step = size * 0.3528 * 1.35
        for line in lines:
            self._room(step)
            self.y += step
            self.page.text(self.margin, self.y, line, size=size, **style)  # type: ignore[arg-type]
        self.y += 1.0

    def table(
        self,
        columns: Sequence[str],
        rows: Sequence[Sequence[str]],
        widths: Sequence[float],
        *,
        size: float = 7.5,
        align: Sequence[str] | None = None,
        bold_rows: Sequence[int] = (),
    ) -> None:
        """A table; ``widths`` in mm (scaled to the text width if they add up to more)."""
        scale = min(1.0, self.width / sum(widths))
        widths = [w * scale for w in widths]
        align = align or ["left"] * len(columns)
        step = size * 0.3528 * 1.5
        wrap_at = [max(4, int(w / (_CHAR_MM * size))) for w in widths]
        heads = [_head_lines(text, w - 1.6, size) for text, w in zip(columns, widths, strict=True)]
        head_rows = max((len(lines) for lines, _ in heads), default=1)

        def header() -> None:
            for line in range(head_rows):
                self.y += step
                x = self.margin
                for (lines, head_size), width, where in zip(heads, widths, align, strict=True):
                    if line < len(lines):
                        anchor = {
                            "left": x + 0.8,
                            "right": x + width - 0.8,
                            "center": x + width / 2,
                        }
                        self.page.text(
                            anchor[where],
                            self.y,
                            lines[line],
                            size=head_size,
                            ha=where,
                            weight="bold",
                        )
                    x += width
            self.page.line(self.margin, self.y + 1.2, self.margin + sum(widths), self.y + 1.2, 0.6)
            self.y += 0.6

        self._room((2 + head_rows) * step)
        header()
        for index, row in enumerate(rows):
            wrapped = [
                textwrap.wrap(str(cell), chars) or [""]
                for cell, chars in zip(row, wrap_at, strict=True)
            ]
            height = max(len(w) for w in wrapped)
            if self.y + height * step > self.bottom:
                self.new_page()
                header()
            for line in range(height):
                self.y += step
                self._cells(
                    [w[line] if line < len(w) else "" for w in wrapped],
                    widths,
                    align,
                    size,
                    weight="bold" if index in bold_rows else "normal",
                )
        self.page.line(self.margin, self.y + 1.2, self.margin + sum(widths), self.y + 1.2, 0.6)
        self.y += 3.0

    def _cells(
        self,
        cells: Sequence[str],
        widths: Sequence[float],
        align: Sequence[str],
        size: float,
        weight: str,
    ) -> None:
        x = self.margin
        for text, width, where in zip(cells, widths, align, strict=True):
            anchor = {"left": x + 0.8, "right": x + width - 0.8, "center": x + width / 2}[where]
            self.page.text(anchor, self.y, text, size=size, ha=where, weight=weight)
            x += width

    def mark(self, word: str, reason: str) -> None:
        """A framed mark across the text width (NOT ADJUSTED, PROVISIONAL): the word large, the reason below."""
        chars = max(20, int((self.width - 8.0) / (_CHAR_MM * 1.1 * 9.0)))  # bold is wider
        lines = textwrap.wrap(reason, chars) or [""]
        height = 14.0 + 4.4 * len(lines)
        self._room(height + 4.0)
        top = self.y + 3.0
        self.page.box(self.margin, top, self.width, height, width=2.0)
        self.page.box(self.margin + 1.0, top + 1.0, self.width - 2.0, height - 2.0, width=0.5)
        self.page.text(
            self.margin + self.width / 2,
            top + 10.0,
            word,
            size=fit_size([word], self.width - 8.0, 20, "bold"),
            weight="bold",
            ha="center",
        )
        for index, line in enumerate(lines):
            self.page.text(self.margin + 4.0, top + 15.5 + 4.4 * index, line, size=9, weight="bold")
        self.y = top + height + 3.0

    def fields(
        self, rows: Sequence[tuple[str, str]], label_mm: float = 55.0, size: float = 9.0
    ) -> None:
        """``label: value`` lines, the label bold, the value wrapped beside it."""
        labels = [_colon(label) for label, _ in rows]
        widest = max((text_width_mm(label, size, "bold") for label in labels), default=0.0)
        if widest + 2.0 > label_mm:  # a longer translation: the values move over, up to a point
            label_mm = min(widest + 2.0, self.width * 0.4)
        chars = max(20, int((self.width - label_mm) / (_CHAR_MM * size)))
        step = size * 0.3528 * 1.45
        for label, (_, value) in zip(labels, rows, strict=True):
            lines = textwrap.wrap(value, chars, break_long_words=False) or [""]
            self._room(step * len(lines))
            self.y += step
            label_size = fit_size([label], label_mm - 2.0, size, "bold")
            self.page.text(self.margin, self.y, label, size=label_size, weight="bold")
            for index, line in enumerate(lines):
                if index:
                    self.y += step
                self.page.text(self.margin + label_mm, self.y, line, size=size)
        self.y += 2.0

    def signatures(self, signatures: Sequence[tuple[str, str]]) -> None:
        """Signature lines side by side: who, their name, the date, a line to sign on."""
        self._room(30.0)
        width = self.width / max(1, len(signatures))
        top = self.y + 4.0
        for index, (role, name) in enumerate(signatures):
            x = self.margin + index * width
            for dx, y, text, weight, ha in signature_texts(role, name, width):
                self.page.text(x + dx, top + y, text, size=9, weight=weight, ha=ha)
        self.y = top + 24.0

    def figure(self, height: float, draw: Callable[[Axes], None]) -> None:
        """An axes of ``height`` mm across the text width, drawn by ``draw``."""
        self._room(height + 8.0)
        axes = self.page.axes(self.margin + 12.0, self.y + 3.0, self.width - 14.0, height)
        draw(axes)
        self.y += height + 14.0

    def finish(self, extra: Sequence[Figure] = ()) -> list[Figure]:
        """Number the pages ("page i of n"); returns the figures, ``extra`` pages appended."""
        total = len(self.pages) + len(extra)
        for number, page in enumerate(self.pages, start=1):
            page.text(
                page.width - self.margin,
                page.height - self.margin + 4.0,
                format_text(
                    translate("Writer", "page {number} of {total}"), number=number, total=total
                ),
                size=7,
                ha="right",
                color="0.35",
            )
        return [page.figure for page in self.pages] + list(extra)


def _colon(label: str) -> str:
    """``label:`` as the language writes a label before its value."""
    return format_text(translate("Writer", "{label}:"), label=label)


def _head_lines(text: str, width_mm: float, size: float) -> tuple[list[str], float]:
    """A column's head: on one line if it fits, else wrapped at words, shrunk if a word is too long."""
    if not text or text_width_mm(text, size, "bold") <= width_mm:
        return [text], size
    words = text.split()
    lines = [words[0]]
    for word in words[1:]:
        joined = f"{lines[-1]} {word}"
        if text_width_mm(joined, size, "bold") <= width_mm:
            lines[-1] = joined
        else:
            lines.append(word)
    if len(lines) > 3:  # never more than three lines: shrink the head on one
        return [text], fit_size([text], width_mm, size, "bold")
    return lines, fit_size(lines, width_mm, size, "bold")


def signature_texts(role: str, name: str, width: float) -> list[tuple[float, float, str, str, str]]:
    """(x, y mm from the block's top left, text, weight, ha) of a signature block ``width`` mm wide.

    The role, then ``Name: …`` and ``Date: ____`` (at the right), then
    ``Signature: ____``; the lines to write on as long as the block allows.
    """
    name_text = format_text(translate("Writer", "Name: {name}"), name=name)
    date_label = translate("Writer", "Date:")
    signature_label = translate("Writer", "Signature:")
    blank = 36
    while blank > 12 and text_width_mm(f"{signature_label} {'_' * blank}", 9) > width - 6.0:
        blank -= 2
    date_text = f"{date_label} {'_' * 12}"
    # the date beside the name while they fit (the English always does), else below it
    beside = text_width_mm(name_text, 9) + 3.0 + text_width_mm(date_text, 9) <= width - 6.0
    return [
        (0.0, 4.0, role, "bold", "left"),
        (0.0, 11.0 if beside else 9.5, name_text, "normal", "left"),
        (width - 6.0, 11.0 if beside else 15.0, date_text, "normal", "right"),
        (0.0, 20.0, f"{signature_label} {'_' * blank}", "normal", "left"),
    ]
