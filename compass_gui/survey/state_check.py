"""An open survey's saved state, read from a file: kept only if a wizard can resume it.

A survey exported unfinished carries its wizard's state (the page, what was
typed, Airy's steps, the corrector positions). Imported, that state is
checked key by key against what the flows write; a state that does not fit
makes the survey importable only as ended (its observations kept, nothing to
resume), so Resume can never meet a value it cannot read. References to
observation ids of the other log (``*_recorded``) are dropped: the ids are
new in this log.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from compass_gui.core.coefficients import COEFFICIENT_NAMES
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.procedures import AIRY_SEQUENCE
from compass_gui.core.records import Correctors
from compass_gui.survey.entries import SOURCE_FIELDS
from compass_gui.survey.full import FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow
from compass_gui.survey.update import UpdateFlow

__all__ = ["PAGES", "checked_state"]

PAGES = {flow.KIND: flow.PAGES for flow in (FullCompensationFlow, LambdaFlow, UpdateFlow)}


class _Bad(ValueError):
    """Why the state cannot be resumed, in the installed language (said at once on import)."""


def _bad(template: str, **values: object) -> _Bad:
    # every template is marked QT_TRANSLATE_NOOP("StateCheck", …) where it is written
    return _Bad(format_text(translate("StateCheck", template), **values))


def _say(template: str, **values: object) -> str:
    """A part of a reason (the thing that is wrong), in the installed language."""
    return format_text(translate("StateCheck", template), **values)


def _texts(value: Any, what: str) -> dict[str, str]:
    if not isinstance(value, dict) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in value.items()
    ):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "{what} is not a set of typed texts"), what=what)
    return dict(value)


def _entries(value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "entries is not an object"))
    for prefix, entry in value.items():
        if not isinstance(entry, dict) or entry.get("source", "direct") not in SOURCE_FIELDS:
            raise _bad(
                QT_TRANSLATE_NOOP("StateCheck", "the entry {prefix!r} has no known source"),
                prefix=prefix,
            )
        _texts(
            entry.get("texts", {}),
            _say(QT_TRANSLATE_NOOP("StateCheck", "the entry {prefix!r}"), prefix=prefix),
        )
    return dict(value)


def _carried(value: Any) -> dict[str, Any]:
    if not isinstance(value, dict) or value.get("source", "direct") not in SOURCE_FIELDS:
        raise _bad(
            QT_TRANSLATE_NOOP("StateCheck", "what the observations carry has no known source")
        )
    _texts(
        value.get("texts", {}), _say(QT_TRANSLATE_NOOP("StateCheck", "what the observations carry"))
    )
    return dict(value)


def _checklist(value: Any) -> dict[str, bool]:
    if not isinstance(value, dict) or not all(isinstance(v, bool) for v in value.values()):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "the checklist is not a set of ticks"))
    return dict(value)


def _number(value: Any, low: float, high: float, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "{what} is not a number"), what=what)
    number = float(value)
    if not (math.isfinite(number) and low <= number <= high):
        raise _bad(
            QT_TRANSLATE_NOOP("StateCheck", "{what} = {value!r} is out of range"),
            what=what,
            value=value,
        )
    return number


def _estimates(value: Any) -> dict[str, float]:
    if not isinstance(value, dict) or not set(value) <= set(COEFFICIENT_NAMES):
        raise _bad(
            QT_TRANSLATE_NOOP("StateCheck", "the running estimate is not a set of coefficients")
        )
    return {
        k: _number(v, -90.0, 90.0, _say(QT_TRANSLATE_NOOP("StateCheck", "estimate {name}"), name=k))
        for k, v in value.items()
    }


def _airy(value: Any) -> list[dict[str, Any]]:
    if not isinstance(value, list) or len(value) > len(AIRY_SEQUENCE):
        raise _bad(
            QT_TRANSLATE_NOOP("StateCheck", "Airy's steps are not a list of the sequence's steps")
        )
    for index, record in enumerate(value):
        if not isinstance(record, dict) or record.get("step") != index:
            raise _bad(
                QT_TRANSLATE_NOOP("StateCheck", "Airy's step {step} is out of order"),
                step=index + 1,
            )
        _number(
            record.get("compass"),
            0.0,
            360.0,
            _say(
                QT_TRANSLATE_NOOP("StateCheck", "the compass heading of step {step}"),
                step=index + 1,
            ),
        )
        _number(
            record.get("deviation"),
            -90.0,
            90.0,
            _say(QT_TRANSLATE_NOOP("StateCheck", "the deviation of step {step}"), step=index + 1),
        )
        if not isinstance(record.get("confirmed"), bool):
            raise _bad(
                QT_TRANSLATE_NOOP("StateCheck", "step {step} does not say whether it was done"),
                step=index + 1,
            )
        if index < len(value) - 1 and not record["confirmed"]:
            raise _bad(
                QT_TRANSLATE_NOOP("StateCheck", "step {step} is unfinished but later steps follow"),
                step=index + 1,
            )
        if not isinstance(record.get("adjusted", True), bool):
            raise _bad(
                QT_TRANSLATE_NOOP(
                    "StateCheck", "step {step} does not say whether the corrector moved"
                ),
                step=index + 1,
            )
        if not isinstance(record.get("positions", {}), dict):
            raise _bad(
                QT_TRANSLATE_NOOP(
                    "StateCheck", "the corrector positions of step {step} are not a record"
                ),
                step=index + 1,
            )
    return [dict(r) for r in value]


def _correctors(value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "the corrector positions are not a record"))
    try:
        Correctors.from_dict(value)
    except (TypeError, ValueError, AttributeError, OverflowError):
        raise _bad(
            QT_TRANSLATE_NOOP("StateCheck", "the corrector positions cannot be read")
        ) from None
    return dict(value)


def _flag(value: Any) -> bool:
    if not isinstance(value, bool):
        raise _bad(QT_TRANSLATE_NOOP("StateCheck", "a yes/no value is not true or false"))
    return value


_KEYS: dict[str, Callable[[Any], Any]] = {
    "fields": lambda v: _texts(v, _say(QT_TRANSLATE_NOOP("StateCheck", "the typed fields"))),
    "entries": _entries,
    "carried": _carried,
    "checklist": _checklist,
    "estimates": _estimates,
    "airy": _airy,
    "airy_skipped": _flag,
    "correctors": _correctors,
}


def checked_state(kind: str, state: Any) -> tuple[dict[str, Any], str]:
    """The state to keep for an imported open survey, and '' — or {} and why it cannot be resumed
    (in the installed language: it is said at once)."""
    if kind not in PAGES:
        return {}, _say(
            QT_TRANSLATE_NOOP("StateCheck", "no procedure is called {kind!r}"), kind=kind
        )
    if not isinstance(state, dict):
        return {}, _say(QT_TRANSLATE_NOOP("StateCheck", "its saved state is not an object"))
    kept: dict[str, Any] = {}
    try:
        page = state.get("page", PAGES[kind][0])
        if page not in PAGES[kind]:
            raise _bad(
                QT_TRANSLATE_NOOP(
                    "StateCheck", "it was on a page {page!r} that this procedure does not have"
                ),
                page=page,
            )
        kept["page"] = page
        for key, value in state.items():
            if key in _KEYS:
                kept[key] = _KEYS[key](value)
            # other keys (observation ids of the log it came from, unknown ones) are dropped
    except _Bad as problem:
        return {}, str(problem)
    return kept, ""
