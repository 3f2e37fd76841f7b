"""The printed pages in the language installed: every text translated, numbers with its decimal comma.

A fake translator marks every word it is given («word»), so a printed word
without the mark went past ``translate()``; one that makes every text longer
and Cyrillic shows that the pages still hold their texts apart; with nothing
installed the pages are English with a decimal point, as compass-cli prints them.
"""

from __future__ import annotations

import re
import subprocess
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.text import Text

from compass_gui import __version__
from compass_gui.core import i18n
from compass_gui.core.book import book_verdict
from compass_gui.core.records import main_observations
from compass_gui.core.swing import fit_swing
from compass_gui.report.book import render_book
from compass_gui.report.card import card_print, render_card
from compass_gui.report.figures import error_figure, residual_figure
from compass_gui.report.page import _Texts, write_pdf
from compass_gui.report.survey import render_report
from compass_gui.store import CompassLog
from compass_gui.survey.demo import seed_demo
from tests.report import test_book_pages as book_data
from tests.report import test_card_conditions_print as card_data
from tests.report.pdf_tools import need, pdf_text

_PLACEHOLDER = re.compile(r"\{[^{}]*\}|%n")
_WORD = re.compile(r"[A-Za-z_][A-Za-z_'’]*")
_LATIN = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
_CYRILLIC = "абцдефгхийклмнопярстужвьызАБЦДЕФГХИЙКЛМНОПЯРСТУЖВЬЫЗ"
_TO_CYRILLIC = str.maketrans(_LATIN, _CYRILLIC)
# what the pages print in every language: cardinal and intercardinal points, units, the UTC
# and the symbols of a formula (m_Hk/H_k, the relative error of the deflector's reading)
_ALWAYS = {"NE", "SE", "SW", "NW", "UTC", "GNSS", "m_Hk", "H_k", "m_H"}


def _outside_placeholders(text: str, change: Callable[[str], str]) -> str:
    """``text`` with ``change`` applied to what lies between its placeholders."""
    parts, last = [], 0
    for match in _PLACEHOLDER.finditer(text):
        parts += [change(text[last : match.start()]), match.group()]
        last = match.end()
    return "".join([*parts, change(text[last:])])


def marking(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """Every word of the text «marked»; placeholders kept (the English plural made as usual)."""
    marked = _outside_placeholders(text, lambda part: _WORD.sub(lambda m: f"«{m.group()}»", part))
    return i18n.english(context, marked, disambiguation, n)


def longer(context: str, text: str, disambiguation: str | None = None, n: int = -1) -> str:
    """A Russian-looking text a third longer than the English: every word in Cyrillic, lengthened."""

    def russian(part: str) -> str:
        return _WORD.sub(
            lambda m: m.group().translate(_TO_CYRILLIC) + "ый"[: len(m.group()) // 3], part
        )

    return i18n.english(context, _outside_placeholders(text, russian), disambiguation, n)


@pytest.fixture(autouse=True)
def english_afterwards() -> Iterator[None]:
    yield
    i18n.install(None, ".")


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> Iterator[CompassLog]:
    log = CompassLog.open(tmp_path_factory.mktemp("log"))
    seed_demo(log)
    yield log
    log.close()


def _words(*texts: object) -> set[str]:
    found: set[str] = set()
    for text in texts:
        if isinstance(text, str):
            found |= set(_WORD.findall(text))
    return found


def _drawn(figures: Sequence[Figure], path: Path) -> list[str]:
    """Every text the pages print, one string each (written to ``path`` first: ticks exist then)."""
    write_pdf(figures, path)
    texts: list[str] = []
    for figure in figures:
        for artist in figure.artists:
            if isinstance(artist, _Texts):
                texts += [item[2] for item in artist._items]
        texts += [t.get_text() for t in figure.findobj(Text)]
    return [t for t in texts if t]


def _bypassing(texts: Sequence[str], data: set[str]) -> set[str]:
    """Words printed without the translator's mark that are not the user's data."""
    bare = {word for text in texts for word in _WORD.findall(re.sub(r"«[^»]*»", " ", text))}
    return {word for word in bare if len(re.findall("[A-Za-z]", word)) > 1} - data - _ALWAYS


def _scenarios(log: CompassLog) -> dict[str, tuple[Callable[[], list[Figure]], set[str]]]:
    """Each kind of printed page, drawn when called, with the words of its data (not translated)."""
    (vessel,) = log.vessels()
    (compass,) = log.compasses(vessel.id)
    cards = log.cards(compass.id)
    full = next(c for c in cards if c.kind == "full")
    survey = log.survey_record(full.survey_id)
    document = log.issued_card(full.id)
    fit = fit_swing(main_observations(survey.log, "full", need_deviation=True))
    demo_words = _words(
        vessel.name, vessel.call_sign, compass.maker, compass.model, compass.serial,
        survey.survey.place, survey.survey.observer, *fit.warnings,
        *(o.note for o in survey.log), *(str(o.inputs) for o in survey.log),
    )  # fmt: skip
    for card in cards:
        c = card
        demo_words |= _words(c.observer, c.place, c.notes, *vars(c.conditions).values())
        demo_words |= _words(
            c.correctors.spheres, c.correctors.flinders_bar, c.correctors.heeling_magnet,
            c.correctors.b_magnets.size, c.correctors.b_magnets.position,
            c.correctors.c_magnets.size, c.correctors.c_magnets.position,
        )  # fmt: skip
    conditions = card_data.CONDITIONS
    card_words = _words(
        card_data.VESSEL.name, card_data.COMPASS.serial, "J. Kowalski", "Gdynia",
        "Residual swing on 8 headings", *vars(conditions).values(),
    )  # fmt: skip
    checks = book_data._book(14)
    verdict = book_verdict(book_data.CARD.coefficients, book_data.CARD.lam, checks)
    book_words = _words(
        book_data.VESSEL.name, book_data.VESSEL.call_sign, book_data.COMPASS.maker,
        book_data.COMPASS.model, "Sirius", "bearing taken twice", "C/O Nowak", "2/O Kowalski",
    )  # fmt: skip
    from compass_gui.core import InstrumentErrors, monte_carlo_update_errors

    errors = InstrumentErrors()
    simulated = monte_carlo_update_errors(
        np.arange(0.0, 360.0, 45.0), errors, 500, rng=np.random.default_rng(1)
    )

    def report() -> list[Figure]:
        return render_report(survey, document, card_number=1)

    def not_adjusted() -> list[Figure]:
        doc = card_data._document(card_data._update(adjusted=False))
        return [render_card(card_print(doc))]

    def unconfirmed() -> list[Figure]:
        doc = card_data._document(card_data._update(adjusted=True))
        return [render_card(card_print(doc))]

    def conditioned() -> list[Figure]:
        doc = card_data._document(card_data._full(conditions=conditions))
        return [render_card(card_print(doc))]

    def book() -> list[Figure]:
        return render_book(
            book_data.VESSEL, book_data.COMPASS, checks, card=book_data.CARD, verdict=verdict,
            card_number=2, unreadable=1,
        )  # fmt: skip

    # the book's verdict is the core's sentence (core.book): its words are its own
    verdict_words = _words(verdict.message, verdict.advice)
    return {
        "demo cards": (
            lambda: [render_card(card_print(log.issued_card(c.id))) for c in cards],
            demo_words,
        ),
        "report": (report, demo_words),
        "not adjusted": (not_adjusted, card_words),
        "unconfirmed": (unconfirmed, card_words),
        "conditions": (conditioned, card_words),
        "book": (book, book_words | verdict_words),
        "errors": (lambda: [error_figure(errors, None, simulated)], set()),
        "residuals": (lambda: [residual_figure(fit)], set()),
    }


SCENARIOS = [
    "demo cards",
    "report",
    "not adjusted",
    "unconfirmed",
    "conditions",
    "book",
    "errors",
    "residuals",
]


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_printed_text_goes_through_the_translator(
    demo: CompassLog, tmp_path: Path, name: str
) -> None:
    i18n.install(marking, ".")
    draw, data = _scenarios(demo)[name]
    texts = _drawn(draw(), tmp_path / "marked.pdf")
    assert any("«" in text for text in texts)
    assert _bypassing(texts, data) == set(), "printed without translate()"


def _boxes(path: Path) -> list[tuple[int, float, float, float, float, str]]:
    """(page, xMin, yMin, xMax, yMax, word) of every word pdftotext finds, and the pages' widths."""
    done = subprocess.run(
        [need(), "-bbox", str(path), "-"], capture_output=True, text=True, check=True
    )
    words = []
    for number, page in enumerate(done.stdout.split("<page ")[1:]):
        for box in re.findall(
            r'<word xMin="([\d.]+)" yMin="([\d.]+)" xMax="([\d.]+)" yMax="([\d.]+)">(.*?)</word>',
            page,
        ):
            words.append((number, *(float(v) for v in box[:4]), box[4]))
    return words


def _page_widths(path: Path) -> list[float]:
    done = subprocess.run(
        [need(), "-bbox", str(path), "-"], capture_output=True, text=True, check=True
    )
    return [float(w) for w in re.findall(r'<page width="([\d.]+)"', done.stdout)]


def _overlaps(path: Path) -> list[str]:
    """Words on one line that run into each other, and words beyond the paper's edge."""
    found = []
    widths = _page_widths(path)
    words = _boxes(path)
    for page, x0, _, x1, _, word in words:
        if x0 < 0 or x1 > widths[page] + 0.5:
            found.append(f"page {page + 1}: {word!r} beyond the edge")
    lines: dict[tuple[int, int], list[tuple[float, float, str]]] = {}
    for page, x0, y0, x1, y1, word in words:
        if y1 - y0 > 3 * (x1 - x0) + 20:  # a rotated axis label: a column of its own
            continue
        lines.setdefault((page, round(y1)), []).append((x0, x1, word))
    for (page, _), line in lines.items():
        line.sort()
        for (_, a1, a), (b0, _, b) in zip(line, line[1:], strict=False):
            if b0 < a1 - 0.6:
                found.append(f"page {page + 1}: {a!r} runs into {b!r}")
    return found


@pytest.mark.parametrize("name", SCENARIOS)
def test_longer_translations_fit_with_a_decimal_comma(
    demo: CompassLog, tmp_path: Path, name: str
) -> None:
    i18n.install(longer, ",")
    draw, _ = _scenarios(demo)[name]
    path = tmp_path / "longer.pdf"
    write_pdf(draw(), path)
    assert _overlaps(path) == []
    text = pdf_text(path)
    assert re.search(r"[а-я]{4}", text)  # the translations are printed
    assert re.search(r"\d,\d", text)  # and the numbers with a comma


_POSITION = re.compile(r"\d+°\d+\.\d'[NSEW]")  # core.position's, as a chart writes it


def _decimal_points(text: str) -> list[str]:
    text = _POSITION.sub(" ", text.replace(f"compass_gui {__version__}", ""))
    return re.findall(r"\S*\d\.\d\S*", text)


def test_the_numbers_print_with_the_decimal_comma(demo: CompassLog, tmp_path: Path) -> None:
    i18n.install(None, ",")
    scenarios = _scenarios(demo)
    for name in ("report", "unconfirmed", "not adjusted", "book", "errors", "residuals"):
        path = tmp_path / f"{name}.pdf"
        write_pdf(scenarios[name][0](), path)
        text = pdf_text(path)
        assert re.search(r"\d,\d", text), name
        # what is left with a point is the user's own text (the notes of the demo's cards)
        points = [p for p in _decimal_points(text) if not p.startswith(("-", "+", "("))]
        assert points == [], name
    # the card's own numbers, each in its place
    path = tmp_path / "card.pdf"
    document = card_data._document(card_data._full())
    write_pdf([render_card(card_print(document))], path)
    text = pdf_text(path, layout=False)
    assert "λ = 0,8800" in text and "(limit 3°)" in text
    assert _decimal_points(text) == []


def test_with_nothing_installed_the_pages_are_english_with_a_point(
    demo: CompassLog, tmp_path: Path
) -> None:
    scenarios = _scenarios(demo)
    expected = {
        "report": ["Compass survey report: full compensation", "Fit of the residual swing"],
        "not adjusted": ["NOT ADJUSTED", "Largest residual deviation", "Name: ", "Signature: "],
        "book": ["COMPASS ERROR BOOK", "Varia-", "page 1 of"],
        "errors": ["Accuracy of a single-heading update of B and C", "Best compass heading"],
        "residuals": ["Residuals of the swing", "degrees of freedom"],
    }
    for name, words in expected.items():
        path = tmp_path / f"{name}.pdf"
        figures = scenarios[name][0]()
        texts = _drawn(figures, path)
        text = pdf_text(path, layout=False)
        for word in words:
            assert word in text, (name, word)
        assert re.search(r"\d\.\d", text), name
        assert not any("«" in t for t in texts)
        assert not re.search(r"\d,\d", text), name
