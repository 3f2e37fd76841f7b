"""Fuzzing the document readers: a value, or an InputError/CompassError, nothing else."""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from compass_gui.core import CompassError
from compass_gui.core.inputs import (
    read_instrument_errors,
    read_model,
    read_observations,
    read_shore,
)
from compass_gui.core.json_fields import Field, loads
from compass_gui.core.record_json import card_from_document, survey_from_document
from tests.fuzz_json import documents, text_of

FAST = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLOW_EXAMPLES = 5000


def _finite_numbers(value: Any) -> None:
    """Every float a reader returns is finite."""
    if isinstance(value, float):
        assert math.isfinite(value), value
    elif isinstance(value, list | tuple):
        for item in value:
            _finite_numbers(item)


def _card(doc: Field) -> Any:
    card = card_from_document(doc)
    _finite_numbers(list(card.card.coefficients.as_array()))
    if card.card.lam is not None:
        assert 0.0 < card.card.lam < 2.0
    return card


def _card_print(doc: Field) -> Any:
    from compass_gui.report.card import card_print

    return card_print(_card(doc))


def _observations(doc: Field) -> Any:
    observations = read_observations(doc["observations"], deviation=False, force=False)
    for o in observations:
        _finite_numbers([o.compass_deg, o.deviation_deg, o.force])
    return observations


def _shore(doc: Field) -> Any:
    shore = read_shore(doc["shore_force"])
    _finite_numbers([shore.mean, shore.spread])
    return shore


def _model(doc: Field) -> Any:
    model = read_model(doc["card"] if doc.has("card") else doc)
    _finite_numbers(list(model.coefficients.as_array()))
    return model


READERS: dict[str, tuple[list[str], Callable[[Field], Any]]] = {
    "card": (["exported_card", "table", "old_table"], _card),
    "survey": (["survey"], survey_from_document),
    "model": (["table", "old_table", "exported_card", "update", "lambda"], _model),
    "observations": (["fit", "lambda", "survey"], _observations),
    "shore": (["fit", "lambda", "survey"], _shore),
    "sigma": (["errors", "update"], lambda doc: read_instrument_errors(doc.get("sigma"))),
    "card_print": (["exported_card", "table"], _card_print),
}


def fuzz_reader(reader: str, data: st.DataObject) -> None:
    names, read = READERS[reader]
    text = text_of(data.draw(documents(data.draw(st.sampled_from(names)))))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            read(Field(loads(text)))
        except CompassError as error:
            assert str(error).strip()


@pytest.mark.parametrize("reader", sorted(READERS))
@settings(FAST, max_examples=40)
@given(data=st.data())
def test_fuzz_reader(reader: str, data: st.DataObject) -> None:
    fuzz_reader(reader, data)


@pytest.mark.slow
@pytest.mark.parametrize("reader", sorted(READERS))
@settings(FAST, max_examples=SLOW_EXAMPLES)
@given(data=st.data())
def test_fuzz_reader_slow(reader: str, data: st.DataObject) -> None:
    fuzz_reader(reader, data)
