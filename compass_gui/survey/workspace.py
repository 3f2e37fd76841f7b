"""What the main window works with, without Qt: the log seen as vessels, compasses and cards.

The window asks the workspace and shows what it gets; the workspace asks the
compass log and the core. Files are read and written here (atomically), so a
malformed file is refused with a message and changes nothing.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.documents import (
    SURVEY_FORMAT,
    Field,
    card_from_document,
    loads,
    survey_from_document,
)
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.history import CardHistory, card_history
from compass_gui.core.model import DeviationModel
from compass_gui.core.records import Card, Compass, Survey, Vessel, check_imo
from compass_gui.core.swing import Observation
from compass_gui.store.log import CompassLog, RecordCount
from compass_gui.store.settings import (
    ANGLE_FORMAT,
    CARD_AGE_LIMIT_DAYS,
    DRIFT_TOLERANCE_DEG,
    RESIDUAL_TOLERANCE_DEG,
    TABLE_STEP,
)

__all__ = [
    "CardContext",
    "open_workspace",
    "CompassNode",
    "DisplayOptions",
    "ImportResult",
    "VesselNode",
    "Workspace",
    "display_options",
    "write_json_atomically",
]

_MAX_IMPORT_BYTES = 5_000_000


@dataclass(frozen=True)
class CompassNode:
    compass: Compass
    cards: tuple[Card, ...]  # oldest first


@dataclass(frozen=True)
class VesselNode:
    vessel: Vessel
    compasses: tuple[CompassNode, ...]


@dataclass(frozen=True)
class CardContext:
    """A card with everything a view needs to show it."""

    vessel: Vessel
    compass: Compass
    card: Card
    observations: tuple[Observation, ...]
    number: int  # 1 for the compass's first card
    previous: Card | None
    is_current: bool

    @property
    def model(self) -> DeviationModel:
        return DeviationModel(self.card.coefficients)


@dataclass(frozen=True)
class ImportResult:
    kind: str  # "card" or "survey"
    vessel: Vessel
    compass: Compass
    card: Card | None = None
    survey: Survey | None = None


def open_workspace(folder: Path | str, today: dt.date | None = None) -> Workspace:
    """Open the compass log in ``folder``; a new one gets the demonstration vessel.

    The demonstration and the mark that the log is set up commit together, so
    a crash during the first start leaves a log that is still new.
    """
    from compass_gui.survey.demo import seed_demo  # the simulator only for a new log

    log = CompassLog.open(folder)
    try:
        if log.is_new:
            with log.transaction():
                seed_demo(log, today)
                log.mark_initialised()
        return Workspace(log, today)
    except BaseException:
        log.close()
        raise


def write_json_atomically(path: Path, document: dict[str, Any]) -> None:
    """Write JSON beside the target and move it into place: never a half file."""
    path = Path(path)
    text = json.dumps(document, indent=2, ensure_ascii=False) + "\n"
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


class Workspace:
    """The compass log as the main window sees it."""

    def __init__(self, log: CompassLog, today: dt.date | None = None) -> None:
        self.log = log
        self._today = today

    @property
    def today(self) -> dt.date:
        return self._today or dt.date.today()

    # --- the navigator ---------------------------------------------------------------

    def tree(self) -> list[VesselNode]:
        return [
            VesselNode(
                vessel,
                tuple(
                    CompassNode(c, tuple(self.log.cards(c.id)))
                    for c in self.log.compasses(vessel.id)
                ),  # type: ignore[arg-type]
            )
            for vessel in self.log.vessels()
        ]

    def card_context(self, card_id: int) -> CardContext:
        card = self.log.card(card_id)
        compass = self.log.compass(card.compass_id)  # type: ignore[arg-type]
        vessel = self.log.vessel(compass.vessel_id)  # type: ignore[arg-type]
        cards = self.log.cards(compass.id)  # type: ignore[arg-type]
        index = next(i for i, c in enumerate(cards) if c.id == card.id)
        current = self.log.current_card(compass.id)  # type: ignore[arg-type]
        return CardContext(
            vessel,
            compass,
            card,
            tuple(self.log.card_observations(card)),
            index + 1,
            cards[index - 1] if index > 0 else None,
            current is not None and current.id == card.id,
        )

    def current_card_context(self, compass_id: int) -> CardContext | None:
        card = self.log.current_card(compass_id)
        return self.card_context(card.id) if card and card.id is not None else None

    def options(self) -> DisplayOptions:
        return display_options(self.log, self.today)

    def history(self, compass_id: int) -> CardHistory:
        return card_history(
            self.log.cards(compass_id),
            self.today,
            age_limit_days=self.log.setting(CARD_AGE_LIMIT_DAYS),
            drift_tolerance_deg=self.log.setting(DRIFT_TOLERANCE_DEG),
        )

    # --- vessels and compasses -----------------------------------------------------------

    def add_vessel(self, name: str, imo: str = "", call_sign: str = "") -> Vessel:
        return self.log.add_vessel(Vessel(name.strip(), check_imo(imo), call_sign.strip()))

    def update_vessel(
        self, vessel_id: int, name: str, imo: str = "", call_sign: str = ""
    ) -> Vessel:
        old = self.log.vessel(vessel_id)
        return self.log.update_vessel(
            replace(old, name=name.strip(), imo=check_imo(imo), call_sign=call_sign.strip())
        )

    def vessel_records(self, vessel_id: int) -> RecordCount:
        return self.log.vessel_records(vessel_id)

    def delete_vessel(self, vessel_id: int, *, with_records: bool = False) -> None:
        self.log.delete_vessel(vessel_id, with_records=with_records)

    def add_compass(
        self, vessel_id: int, position: str, maker: str = "", model: str = "", serial: str = ""
    ) -> Compass:
        return self.log.add_compass(
            Compass(vessel_id, position, maker.strip(), model.strip(), serial.strip())
        )  # type: ignore[arg-type]

    def update_compass(
        self, compass_id: int, position: str, maker: str = "", model: str = "", serial: str = ""
    ) -> Compass:
        old = self.log.compass(compass_id)
        return self.log.update_compass(
            replace(old, position=position, maker=maker, model=model, serial=serial)
        )  # type: ignore[arg-type]

    def compass_records(self, compass_id: int) -> RecordCount:
        return self.log.compass_records(compass_id)

    def delete_compass(self, compass_id: int, *, with_records: bool = False) -> None:
        self.log.delete_compass(compass_id, with_records=with_records)

    # --- files ------------------------------------------------------------------------------

    def import_file(self, path: Path | str) -> ImportResult:
        """Import a card or survey file; InputError (nothing changed) if it is not one."""
        path = Path(path)
        try:
            size = path.stat().st_size
            if size > _MAX_IMPORT_BYTES:
                raise InputError(path.name, "is too large to be a card or a survey")
            raw = path.read_bytes()
        except OSError as error:
            raise InputError(path.name, f"cannot be read ({error.strerror})") from None
        try:
            data = loads(raw)
            if not isinstance(data, dict):
                raise InputError("", "expected a card or a survey (a JSON object)")
            doc = Field(data)
            if data.get("format") == SURVEY_FORMAT:
                survey_doc = survey_from_document(doc)
                survey = self.log.import_survey(survey_doc)
                compass = self.log.compass(survey.compass_id)  # type: ignore[arg-type]
                return ImportResult(
                    "survey", self.log.vessel(compass.vessel_id), compass, survey=survey
                )  # type: ignore[arg-type]
            card_doc = card_from_document(doc)
            card = self.log.import_card(card_doc)
            compass = self.log.compass(card.compass_id)  # type: ignore[arg-type]
            return ImportResult("card", self.log.vessel(compass.vessel_id), compass, card=card)  # type: ignore[arg-type]
        except InputError as error:
            raise InputError(path.name, str(error)) from None
        except CompassError as error:
            raise InputError(path.name, str(error)) from None

    def export_card(self, card_id: int, path: Path | str) -> None:
        write_json_atomically(Path(path), self.log.export_card(card_id))

    def export_survey(self, survey_id: int, path: Path | str) -> None:
        write_json_atomically(Path(path), self.log.export_survey(survey_id))

    def suggested_card_filename(self, card_id: int) -> str:
        context = self.card_context(card_id)
        name = (
            "".join(ch if ch.isalnum() else "-" for ch in context.vessel.name).strip("-")
            or "vessel"
        )
        return f"card-{name}-{context.compass.position}-{context.card.issued.isoformat()}.json"


@dataclass(frozen=True)
class DisplayOptions:
    """How the views show numbers, from the settings."""

    table_step_deg: int = 10
    angle_format: str = "decimal"  # or "dm"
    residual_tolerance_deg: float = 3.0
    card_age_limit_days: int = 365
    today: dt.date = dt.date(2000, 1, 1)

    def deviation(self, value: float, decimals: int = 1) -> str:
        return format_deviation(
            value, decimals, style="dm" if self.angle_format == "dm" else "sign"
        )

    def heading(self, value: float, decimals: int = 1) -> str:
        return format_heading(value, decimals, dm=self.angle_format == "dm")


def display_options(log: CompassLog, today: dt.date) -> DisplayOptions:
    return DisplayOptions(
        log.setting(TABLE_STEP),
        log.setting(ANGLE_FORMAT),
        log.setting(RESIDUAL_TOLERANCE_DEG),
        log.setting(CARD_AGE_LIMIT_DAYS),
        today,
    )
