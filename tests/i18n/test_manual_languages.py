"""The manual in every language has the sections the program opens, in the same order,
with the same links and the same structure as the English one."""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path

import pytest

FOLDER = Path(__file__).resolve().parents[2] / "compass_gui" / "resources" / "manual"
LANGUAGES = ("ru", "pl")


class _Outline(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[str] = []
        self.ids: list[str] = []
        self.links: list[str] = []
        self.lang = ""
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        values = dict(attrs)
        if values.get("id"):
            self.ids.append(str(values["id"]))
        if (values.get("href") or "").startswith("#"):
            self.links.append(str(values["href"]))
        if tag == "html":
            self.lang = values.get("lang") or ""

    def handle_endtag(self, tag: str) -> None:
        self.tags.append("/" + tag)

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def _outline(name: str) -> _Outline:
    parser = _Outline()
    parser.feed((FOLDER / name).read_text(encoding="utf-8"))
    return parser


@pytest.mark.parametrize("language", LANGUAGES)
def test_the_manual_has_the_same_sections_links_and_structure(language: str) -> None:
    english, translated = _outline("manual.html"), _outline(f"manual.{language}.html")
    assert translated.ids == english.ids
    assert translated.links == english.links
    assert set(translated.links) <= {"#" + i for i in translated.ids}
    assert translated.tags == english.tags
    assert translated.lang == language


@pytest.mark.parametrize("language", LANGUAGES)
def test_the_manual_is_written_in_its_language(language: str) -> None:
    text = " ".join(_outline(f"manual.{language}.html").text)
    letters = [c for c in text if c.isalpha()]
    if language == "ru":
        cyrillic = sum("а" <= c.lower() <= "я" or c in "ёЁ" for c in letters)
        assert cyrillic > 0.7 * len(letters)
    else:
        assert sum(c in "ąćęłńóśźżĄĆĘŁŃÓŚŹŻ" for c in letters) > 200
        assert " dewiacj" in text and " nabieżnik" in text
