"""Keep the translations of compass-gui: .ts sources from the code, .qm files from the .ts.

    uv run python resources/translations/make_translations.py            # update .ts, build .qm
    uv run python resources/translations/make_translations.py --release  # only build .qm
    uv run python resources/translations/make_translations.py --fill M.json …  # take translations
    uv run python resources/translations/make_translations.py --missing  # what is not translated
    uv run python resources/translations/make_translations.py --reuse    # as elsewhere translated

The sources are ``compass_gui/resources/i18n/compass_gui_{ru,pl,en}.ts``: Qt Linguist
opens them. ``pyside6-lupdate`` finds every ``tr()``, ``translate()`` and
``QT_TRANSLATE_NOOP()`` in the package (``-no-obsolete``, no line numbers, so a
moved line changes nothing); the English file holds only the plural forms,
which are made here from the ``(s)`` convention: ``"%n check(s)"`` → ``"1 check"``,
``"3 checks"``. ``pyside6-lrelease`` builds the ``.qm`` files the program
loads, next to the sources; tests/i18n checks that they are up to date and
that nothing is left untranslated.

A memory (``--fill``) is a JSON list of ``{"context", "source", "ru", "pl"}``
(a numerus message gives a list of three forms, as Russian and Polish have);
it fills what is unfinished in the .ts files, whatever line the text is on (a text
moved to another context takes its translation along).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "compass_gui"
FOLDER = PACKAGE / "resources" / "i18n"
LANGUAGES = ("ru", "pl")  # translated in full; English only for its plural forms
NUMERUS_FORMS = {"ru": 3, "pl": 3, "en": 2}
# placeholders that a translation must keep: {name}, {name:spec}, %n, %1
PLACEHOLDER = re.compile(r"\{[A-Za-z_][A-Za-z0-9_]*(?:![rsa])?(?::[^{}]*)?\}|%n|%L?\d")
MNEMONIC = re.compile(r"&(?=[^&\s])")


def ts_path(language: str) -> Path:
    return FOLDER / f"compass_gui_{language}.ts"


def qm_path(language: str) -> Path:
    return FOLDER / f"compass_gui_{language}.qm"


def sources() -> list[Path]:
    """The package's Python files that lupdate reads (compass-cli's own modules stay English)."""
    return sorted(
        path
        for path in PACKAGE.rglob("*.py")
        if "__pycache__" not in path.parts and not path.name.startswith("cli")
    )


def _tool(name: str) -> str:
    folder = Path(sys.executable).parent
    found = folder / name
    return str(found) if found.exists() else name


def lupdate(files: Iterable[Path], targets: Iterable[Path], *, plural_only: bool = False) -> None:
    """Run pyside6-lupdate: every marked text of ``files`` into each .ts of ``targets``."""
    command = [_tool("pyside6-lupdate"), "-no-obsolete", "-locations", "none", "-silent"]
    if plural_only:
        command.append("-pluralonly")
    command += [str(f) for f in files] + ["-ts"] + [str(t) for t in targets]
    subprocess.run(command, check=True, cwd=ROOT)


def lrelease(ts: Path, qm: Path) -> None:
    subprocess.run(
        [_tool("pyside6-lrelease"), "-silent", "-nounfinished", str(ts), "-qm", str(qm)],
        check=True,
        cwd=ROOT,
    )


@dataclass
class Message:
    context: str
    source: str
    element: ET.Element

    @property
    def numerus(self) -> bool:
        return self.element.get("numerus") == "yes"

    @property
    def translation(self) -> ET.Element:
        found = self.element.find("translation")
        if found is None:
            found = ET.SubElement(self.element, "translation")
        return found

    @property
    def finished(self) -> bool:
        t = self.translation
        if t.get("type") in ("unfinished", "vanished", "obsolete"):
            return False
        if self.numerus:
            forms = [f.text or "" for f in t.findall("numerusform")]
            return bool(forms) and all(forms)
        return bool(t.text)

    def forms(self) -> list[str]:
        t = self.translation
        if self.numerus:
            return [f.text or "" for f in t.findall("numerusform")]
        return [t.text or ""]

    def set(self, forms: list[str]) -> None:
        t = self.translation
        for child in list(t):
            t.remove(child)
        t.text = None
        if self.numerus:
            for form in forms:
                ET.SubElement(t, "numerusform").text = form
        else:
            t.text = forms[0]
        t.attrib.pop("type", None)


def read_ts(path: Path) -> tuple[ET.ElementTree, list[Message]]:
    tree = ET.parse(path)
    messages = []
    for context in tree.getroot().iter("context"):
        name = context.findtext("name") or ""
        for message in context.iter("message"):
            messages.append(Message(name, message.findtext("source") or "", message))
    return tree, messages


def write_ts(tree: ET.ElementTree, path: Path) -> None:
    ET.indent(tree, space="    ")
    body = ET.tostring(tree.getroot(), encoding="unicode")
    path.write_text(
        '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + body + "\n", encoding="utf-8"
    )


def english_forms(source: str) -> list[str]:
    """The English singular and plural of a ``%n … (s)`` (or ``(es)``) text."""
    from compass_gui.core.i18n import english_plural

    return [english_plural(source, 1), english_plural(source, 2)]


def problems(message: Message, forms: list[str], language: str) -> Iterator[str]:
    """What is wrong with ``forms`` as the translation of ``message`` (nothing: it may be used)."""
    want = NUMERUS_FORMS[language] if message.numerus else 1
    if len(forms) != want:
        yield f"{len(forms)} forms, {want} wanted"
    expected = sorted(set(PLACEHOLDER.findall(message.source)))
    for form in forms:
        if not form.strip():
            yield "an empty form"
            continue
        got = sorted(set(PLACEHOLDER.findall(form)))
        if got != expected and not (message.numerus and set(got) <= set(expected)):
            yield f"placeholders {got} instead of {expected} in {form!r}"
        if MNEMONIC.search(message.source) and not MNEMONIC.search(form):
            yield f"the keyboard shortcut (&) is lost in {form!r}"


def load_memory(paths: Iterable[Path]) -> dict[tuple[str, str], dict[str, object]]:
    memory: dict[tuple[str, str], dict[str, object]] = {}
    for path in paths:
        for entry in json.loads(path.read_text(encoding="utf-8")):
            memory[(entry["context"], entry["source"])] = entry
    return memory


def fill(memory: dict[tuple[str, str], dict[str, object]]) -> list[str]:
    """Take the memory's translations into the .ts files; what could not be taken, in words."""
    said = []
    by_source = {source: entry for (_, source), entry in memory.items()}
    for language in LANGUAGES:
        tree, messages = read_ts(ts_path(language))
        for message in messages:
            if message.finished:
                continue
            entry = memory.get((message.context, message.source)) or by_source.get(message.source)
            if entry is None or language not in entry:
                continue
            value = entry[language]
            forms = [str(v) for v in value] if isinstance(value, list) else [str(value)]
            wrong = list(problems(message, forms, language))
            if wrong:
                said.append(f"{language} {message.context}: {message.source!r}: {'; '.join(wrong)}")
                continue
            message.set(forms)
        write_ts(tree, ts_path(language))
    return said


def fill_english() -> None:
    path = ts_path("en")
    tree, messages = read_ts(path)
    for message in messages:
        if message.numerus:
            message.set(english_forms(message.source))
    write_ts(tree, path)


def reuse() -> list[str]:
    """Fill what is unfinished from the same English translated in another context; what was taken."""
    taken = []
    for language in LANGUAGES:
        tree, messages = read_ts(ts_path(language))
        done = {(m.source, m.numerus): m.forms() for m in messages if m.finished}
        for message in messages:
            forms = done.get((message.source, message.numerus))
            if message.finished or forms is None or list(problems(message, forms, language)):
                continue
            message.set(forms)
            taken.append(f"{language} {message.context}: {message.source!r}")
        write_ts(tree, ts_path(language))
    return taken


def missing(language: str) -> list[Message]:
    _, messages = read_ts(ts_path(language))
    return [m for m in messages if not m.finished]


def update() -> None:
    FOLDER.mkdir(parents=True, exist_ok=True)
    files = sources()
    lupdate(files, [ts_path(language) for language in LANGUAGES])
    lupdate(files, [ts_path("en")], plural_only=True)
    fill_english()
    for language in LANGUAGES:  # one layout whoever wrote last (lupdate's or ours): no churn
        tree, _ = read_ts(ts_path(language))
        write_ts(tree, ts_path(language))


def release() -> None:
    for language in (*LANGUAGES, "en"):
        lrelease(ts_path(language), qm_path(language))


def extracted(files: Iterable[Path]) -> list[tuple[str, str, bool]]:
    """(context, source, numerus) of every marked text in ``files``, as lupdate finds them."""
    with tempfile.TemporaryDirectory() as folder:
        target = Path(folder) / "x_ru.ts"
        lupdate(files, [target])
        _, messages = read_ts(target)
    return [(m.context, m.source, m.numerus) for m in messages]


def check(files: list[Path], memory: dict[tuple[str, str], dict[str, object]]) -> int:
    """Print each marked text of ``files`` that the memory does not translate well; 1 if any."""
    bad = 0
    for context, source, numerus in extracted(files):
        entry = memory.get((context, source))
        message = Message(
            context, source, ET.Element("message", numerus="yes" if numerus else "no")
        )
        for language in LANGUAGES:
            value = None if entry is None else entry.get(language)
            if value is None:
                print(f"missing {language}\t{context}\t{source}")
                bad += 1
                continue
            forms = [str(v) for v in value] if isinstance(value, list) else [str(value)]
            for problem in problems(message, forms, language):
                print(f"wrong {language}\t{context}\t{source}\t{problem}")
                bad += 1
    print(f"{bad} problems", file=sys.stderr)
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--release", action="store_true", help="only build the .qm files")
    parser.add_argument("--fill", nargs="+", type=Path, metavar="MEMORY", help="take translations")
    parser.add_argument("--missing", action="store_true", help="list what is not translated")
    parser.add_argument(
        "--reuse",
        action="store_true",
        help="translate an untranslated text as the same English is translated in another context",
    )
    parser.add_argument(
        "--check",
        nargs="+",
        type=Path,
        metavar="FILE",
        help="say which marked texts of these files a memory (--fill) lacks or gets wrong",
    )
    args = parser.parse_args(argv)
    if args.check:
        return check(args.check, load_memory(args.fill or []))
    if args.missing:
        count = 0
        for language in LANGUAGES:
            for message in missing(language):
                print(f"{language}\t{message.context}\t{message.source}")
                count += 1
        return 1 if count else 0
    if not args.release:
        update()
    if args.fill:
        for line in fill(load_memory(args.fill)):
            print(line, file=sys.stderr)
    if args.reuse:
        for line in reuse():
            print(f"reused: {line}")
    release()
    for language in LANGUAGES:
        left = len(missing(language))
        print(f"{language}: {len(read_ts(ts_path(language))[1])} texts, {left} not translated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
