"""Imports: the same record twice is refused, an open survey comes in only if it can be resumed."""

from __future__ import annotations

import datetime as dt
import json
import math
from pathlib import Path

import pytest

from compass_gui.core.errors import InputError
from compass_gui.survey.update import UpdateFlow
from compass_gui.survey.workspace import Workspace, open_workspace, read_import

TODAY = dt.date(2026, 12, 13)


@pytest.fixture
def workspace(tmp_path: Path) -> Workspace:
    opened = open_workspace(tmp_path / "log", TODAY)
    yield opened
    opened.log.close()


def _counts(workspace: Workspace) -> tuple[int, int, int]:
    log = workspace.log
    compasses = [c for v in log.vessels() for c in log.compasses(v.id)]
    return (
        len(compasses),
        sum(len(log.cards(c.id)) for c in compasses),
        sum(len(log.surveys(c.id)) for c in compasses),
    )


CARD = {
    "vessel": {"name": "Baltic Trader", "imo": "9074729"},
    "compass": {"serial": "S-99"},
    "date": "2026-06-01",
    "coefficients": {"A": 0.2, "B": 1.5, "C": -0.5, "D": 1.0, "E": 0.1},
    "lambda": 0.9,
}


def test_the_same_card_twice_is_refused_and_adds_nothing(
    workspace: Workspace, tmp_path: Path
) -> None:
    path = tmp_path / "card.json"
    path.write_text(json.dumps(CARD), encoding="utf-8")
    first = workspace.import_file(path)
    before = _counts(workspace)
    with pytest.raises(InputError, match="already in the compass log; nothing was added"):
        workspace.import_file(path)
    assert _counts(workspace) == before
    # exported and imported again (degrees at full precision): the same card
    out = tmp_path / "again.json"
    workspace.export_card(first.card.id, out)
    with pytest.raises(InputError, match="already in the compass log"):
        workspace.import_file(out)
    # a different card of the same compass is welcome
    path.write_text(json.dumps(CARD | {"date": "2026-07-01"}), encoding="utf-8")
    workspace.import_file(path)
    assert _counts(workspace)[1] == before[1] + 1


def _open_update_survey(workspace: Workspace, tmp_path: Path) -> Path:
    """An update survey left on its observation page, exported to a file."""
    log = workspace.log
    compass = log.compasses(log.vessels()[0].id)[0]
    flow = UpdateFlow.start(log, compass.id)
    flow.set_field("observer", "Second officer")
    flow.leave("start")
    flow.set_field("shore_readings", "44.4 44.5")
    flow.leave("shore")
    path = tmp_path / "survey.json"
    workspace.export_survey(flow.survey.id, path)
    flow.abandon()
    return path


def test_an_open_survey_that_can_be_resumed_comes_in_open(
    workspace: Workspace, tmp_path: Path
) -> None:
    path = _open_update_survey(workspace, tmp_path)
    document = json.loads(path.read_text(encoding="utf-8"))
    # another ship's log: the demo vessel is never matched, so give it a name of its own
    document["vessel"]["name"] = "MV Other"
    path.write_text(json.dumps(document), encoding="utf-8")
    assert "shore_recorded" in document["state"]  # an observation id of the log it came from
    result = workspace.import_file(path)
    assert result.survey is not None and result.survey.status == "open" and not result.note
    assert "shore_recorded" not in result.survey.state
    assert result.survey.state["page"] == "observation"
    assert result.survey.state["fields"]["observer"] == "Second officer"


@pytest.mark.parametrize(
    "state",
    [
        {"page": "nowhere"},
        {"page": "airy", "airy": [{"step": 99, "compass": 0, "deviation": 1, "confirmed": True}]},
        {
            "page": "airy",
            "airy": [{"step": 0, "compass": "north", "deviation": 1, "confirmed": True}],
        },
        {
            "page": "airy",
            "airy": [{"step": 0, "compass": 0, "deviation": 1e308, "confirmed": True}],
        },
        {"fields": {"observer": 5}},
        {"entries": {"swing": {"source": "astrology", "texts": {}}}},
        {"correctors": {"b_magnets": {"count": "many"}}},
        {"estimates": {"B": float("nan")}},
        {"checklist": {"level": "yes"}},
        [1, 2, 3],
    ],
)
def test_an_open_survey_whose_state_cannot_be_resumed_comes_in_ended(
    workspace: Workspace, tmp_path: Path, state: object
) -> None:
    path = _open_update_survey(workspace, tmp_path)
    document = json.loads(path.read_text(encoding="utf-8"))
    document |= {"kind": "full", "state": state}
    document["vessel"]["name"] = "MV Other"
    path.write_text(json.dumps(document), encoding="utf-8")
    try:
        result = workspace.import_file(path)
    except InputError:
        return  # refused outright (e.g. NaN is no JSON): also nothing to resume
    assert result.survey is not None and result.survey.status == "abandoned"
    assert "cannot be resumed" in result.note
    assert result.survey.state == {}
    assert workspace.log.observations(result.survey.id)  # the readings are kept


def test_reading_a_file_needs_no_log(tmp_path: Path) -> None:
    path = tmp_path / "card.json"
    path.write_text(json.dumps(CARD), encoding="utf-8")
    read = read_import(path)  # what runs off the GUI thread
    assert read.name == "card.json" and read.document.vessel.name == "Baltic Trader"


def test_a_card_issued_already_expired_reads_back(workspace: Workspace, tmp_path: Path) -> None:
    # an update that left the compass out of tolerance keeps the expiry of the card it updated
    path = tmp_path / "expired.json"
    path.write_text(
        json.dumps(CARD | {"date": "2026-12-10", "valid_until": "2026-12-01", "kind": "update"}),
        encoding="utf-8",
    )
    read = read_import(path)
    assert read.document.card.valid_until == dt.date(2026, 12, 1)


def test_an_old_cards_table_is_kept_beside_the_fitted_curve(
    workspace: Workspace, tmp_path: Path
) -> None:
    table = [
        {
            "compass": h,
            "deviation": round(1.5 * math.sin(math.radians(h)), 1),
        }
        for h in range(0, 360, 30)
    ]
    table[3]["deviation"] += 2.0  # a misprint on the old card at 090°
    document = {k: v for k, v in CARD.items() if k != "coefficients"} | {"table": table}
    path = tmp_path / "old.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    result = workspace.import_file(path)
    card = result.card
    assert card is not None
    assert "Converted from an old card's table of 12 headings" in card.notes
    assert "⚠ The old table departs from a deviation curve" in card.notes
    context = workspace.card_context(card.id)
    assert [o.compass_deg for o in context.observations] == [float(h) for h in range(0, 360, 30)]
    assert workspace.log.observations(card.survey_id)[0].source == "old table"
