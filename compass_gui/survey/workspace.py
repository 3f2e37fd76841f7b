"""What the main window works with, without Qt: the log seen as vessels, compasses and cards.

The window asks the workspace and shows what it gets; the workspace asks the
compass log and the core. Files are read and written here (atomically), so a
malformed file is refused with a message and changes nothing.
"""

from __future__ import annotations

import datetime as dt
import json
from concurrent.futures import Future
from contextlib import suppress
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, TypeVar

from compass_gui.atomic_files import write_atomically
from compass_gui.core.angles import format_deviation, format_heading
from compass_gui.core.card_check import check_card
from compass_gui.core.errors import CompassError, InputError, error_text
from compass_gui.core.history import CardHistory, card_history
from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_text, translate
from compass_gui.core.inputs import old_table_departure
from compass_gui.core.json_fields import Field, loads
from compass_gui.core.record_json import (
    SURVEY_FORMAT,
    card_from_document,
    card_to_document,
    survey_from_document,
    survey_to_document,
)
from compass_gui.core.records import (
    COMPASS_POSITIONS,
    Card,
    CardConditions,
    Compass,
    CompassCheck,
    CompassPosition,
    IssuedCard,
    Survey,
    SurveyRecord,
    Vessel,
    check_imo,
)
from compass_gui.core.settings import (
    ALL_SETTINGS,
    ANGLE_FORMAT,
    CARD_AGE_LIMIT_DAYS,
    DRIFT_TOLERANCE_DEG,
    OBSERVER,
    RESIDUAL_TOLERANCE_DEG,
    TABLE_STEP,
    UPDATE_TOLERANCE_DEG,
    Setting,
)
from compass_gui.store import HasRecordsError, RecordNotFoundError, StoreError
from compass_gui.store.backups import BackupInfo
from compass_gui.store.log import CardRow, CompassLog, RecordCount
from compass_gui.store.recovery import RecoveryReport
from compass_gui.survey.flow import FlowError, SurveyFlow
from compass_gui.survey.full import FullCompensationFlow
from compass_gui.survey.shielding_flow import LambdaFlow
from compass_gui.survey.state_check import checked_state
from compass_gui.survey.update import UpdateFlow

if TYPE_CHECKING:  # the book's estimate is loaded when the book is first judged
    from compass_gui.core.book import BookEstimate, BookVerdict

__all__ = [
    "BackupInfo",
    "CardRow",
    "CompassNode",
    "DisplayOptions",
    "FLOWS",
    "FlowError",
    "HasRecordsError",
    "ImportDocument",
    "ImportResult",
    "RecordCount",
    "RecordNotFoundError",
    "RecoveryReport",
    "StoreError",  # what the window catches of the log's failures, without importing the store
    "UnfinishedRow",
    "VesselNode",
    "Workspace",
    "display_options",
    "open_workspace",
    "read_import",
    "write_json_atomically",
]

_MAX_IMPORT_BYTES = 5_000_000


class UnfinishedRow(NamedTuple):
    """A survey left open on a compass, as the navigator and the card view list it."""

    id: int
    compass_id: int
    kind: str  # "full", "lambda" or "update"
    started: dt.datetime


@dataclass(frozen=True)
class CompassNode:
    """A compass in the navigator, with its cards as light rows (the cards are read when picked)."""

    compass: Compass
    cards: tuple[CardRow, ...]  # oldest first
    unfinished: tuple[UnfinishedRow, ...] = ()  # surveys left open on it, newest first


@dataclass(frozen=True)
class VesselNode:
    vessel: Vessel
    compasses: tuple[CompassNode, ...]


@dataclass(frozen=True)
class ImportResult:
    kind: str  # "card" or "survey"
    vessel: Vessel
    compass: Compass
    card: Card | None = None
    survey: Survey | None = None
    note: str = ""  # what the user should know about how it came in


@dataclass(frozen=True)
class ImportDocument:
    """A card or survey file read and checked, not yet in the log."""

    name: str  # the file's name, for messages
    document: IssuedCard | SurveyRecord
    size: int


LARGE_IMPORT_BYTES = 200_000
_BOOK = QT_TRANSLATE_NOOP(
    "InputField", "compass error book"
)  # read off the GUI thread, with progress, above this


def _with_table_note(document: IssuedCard) -> Card:
    """An old card converted from its table says how far the table departs from the exact curve."""
    departure = old_table_departure(document.table, document.model)
    # the card's note, in the language of the day it is imported (free text, kept as written)
    note = format_text(
        translate(
            "Workspace",
            "Converted from an old card's table of {headings} headings: the exact curve departs "
            "from it by at most {largest:.2f}° (at {heading}).",
        ),
        headings=len(document.table),
        largest=abs(departure.largest_deg),
        heading=format_heading(departure.compass_deg, 0),
    )
    if departure.warning:
        note += f" ⚠ {departure.warning[0].upper()}{departure.warning[1:]}."
    return replace(document.card, notes=f"{note} {document.card.notes}".strip())


def read_import(path: Path | str) -> ImportDocument:
    """Read and check a card or survey file (no log needed: safe off the GUI thread).

    InputError, naming the file, if it is not a card or a survey we can take.
    """
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > _MAX_IMPORT_BYTES:
            raise InputError(
                path.name, QT_TRANSLATE_NOOP("InputError", "is too large to be a card or a survey")
            )
        raw = path.read_bytes()
    except OSError as error:
        raise InputError(
            path.name,
            QT_TRANSLATE_NOOP("InputError", "cannot be read ({why})"),
            why=error.strerror,
        ) from None
    try:
        data = loads(raw)
        if not isinstance(data, dict):
            raise InputError(
                "", QT_TRANSLATE_NOOP("InputError", "expected a card or a survey (a JSON object)")
            )
        doc = Field(data)
        if data.get("format") == SURVEY_FORMAT:
            document: IssuedCard | SurveyRecord = survey_from_document(doc)
        else:
            document = card_from_document(doc)
            check_card(document.card)
            if document.table and not document.observations:
                document = replace(document, card=_with_table_note(document))
    except CompassError as error:
        raise InputError(path.name, "{error}", error=error) from None
    return ImportDocument(path.name, document, size)


FLOWS: dict[str, type[SurveyFlow]] = {
    flow.KIND: flow for flow in (FullCompensationFlow, LambdaFlow, UpdateFlow)
}
T = TypeVar("T", int, float, str)


def _position(text: str) -> CompassPosition:
    """A compass position as the dialog gives it (InputError for anything else)."""
    if text not in COMPASS_POSITIONS:
        raise InputError(
            QT_TRANSLATE_NOOP("InputField", "compass position"),
            QT_TRANSLATE_NOOP("InputError", "must be one of {positions}"),
            positions=", ".join(COMPASS_POSITIONS),
        )
    return text  # narrowed by the check above


def open_workspace(
    folder: Path | str, today: dt.date | None = None, *, wait_for_backup: bool = True
) -> Workspace:
    """Open the compass log in ``folder``; a new one gets the demonstration vessel.

    The demonstration and the mark that the log is set up commit together, so
    a crash during the first start leaves a log that is still new. The backup
    at start (:meth:`Workspace.back_up_at_start`) is begun here; with
    ``wait_for_backup`` False it goes on while the window is built and shown
    (the application's way: it copies the whole file).
    """
    from compass_gui.survey.demo import seed_demo  # the simulator only for a new log

    log = CompassLog.open(folder)
    try:
        if log.is_new:
            with log.transaction():
                seed_demo(log, today)
                log.mark_initialised()
        workspace = Workspace(log, today)
        started = workspace.back_up_at_start()
        if started is not None and wait_for_backup:
            started.exception()  # waits; a failure is in start_backup_problem
        return workspace
    except BaseException:
        log.close()
        raise


def write_json_atomically(path: Path, document: dict[str, Any]) -> None:
    """Write JSON beside the target and move it into place: never a half file (see atomic_files)."""
    text = json.dumps(document, indent=2, ensure_ascii=False) + "\n"
    write_atomically(path, lambda temporary: temporary.write_text(text, encoding="utf-8"))


class Workspace:
    """The compass log as the main window sees it."""

    _start_backup: Future[BackupInfo] | None = None

    def __init__(self, log: CompassLog, today: dt.date | None = None) -> None:
        self.log = log
        self._today = today

    @property
    def today(self) -> dt.date:
        return self._today or dt.date.today()

    # --- backups and recovery ----------------------------------------------------------

    @property
    def recovery(self) -> RecoveryReport | None:
        """What was done with a damaged log at start (set aside, a fresh one begun), if anything."""
        return self.log.recovery

    def back_up_at_start(self) -> Future[BackupInfo] | None:
        """Begin the backup made as the program starts, on a thread of its own.

        None for a log made or set aside at this start: nothing of the user's
        to keep. A failure is never fatal: :attr:`start_backup_problem` tells it.
        """
        if self.log.created or self.log.recovery is not None:
            return None
        self._start_backup = self.log.backup_in_background()
        return self._start_backup

    def start_backup_done(self, wait: float = 0.0) -> bool:
        """True once the backup at start has ended (or if none was begun); waits up to ``wait`` s."""
        started = self._start_backup
        if started is None or started.done():
            return True
        with suppress(TimeoutError):
            started.exception(timeout=wait)
        return started.done()

    @property
    def start_backup_problem(self) -> str:
        """Why the backup at start failed, in words ('' if it did not, or is still running)."""
        started = self._start_backup
        if started is None or not started.done():
            return ""
        error = started.exception()
        if error is None:
            return ""
        return translate("Backup", "No backup was made at start: {error}").format(
            error=error_text(error)
        )

    def backup(self) -> BackupInfo:
        """Back the log up now (checked; the last ten are kept)."""
        return self.log.backup()

    def backups(self) -> list[BackupInfo]:
        """The backups, newest first: when, how large, how many cards."""
        return self.log.backups()

    def latest_backup(self) -> BackupInfo | None:
        """The newest backup that can be read, if any."""
        return next((b for b in self.backups() if b.usable), None)

    def restore_backup(self, backup: BackupInfo | Path) -> BackupInfo | None:
        """Replace the log's content with ``backup``; the log as it was is backed up first.

        Returns that safety backup (restoring it undoes this), or None if the
        log held nothing. StoreError (nothing changed) if the backup is damaged.
        """
        return self.log.restore(backup)

    # --- the navigator ---------------------------------------------------------------

    def tree(self) -> list[VesselNode]:
        """Every vessel, compass, card and unfinished survey, in the navigator's order.

        One light read of the log, and one query for the surveys left open.
        No card is read whole or checked here: a damaged card is listed like
        any other and refused when it is picked (:meth:`card_context`).
        """
        outline = self.log.outline()
        cards: dict[int, list[CardRow]] = {}
        for card in outline.cards:
            cards.setdefault(card.compass_id, []).append(card)
        unfinished: dict[int, list[UnfinishedRow]] = {}
        for survey in self.log.open_surveys():  # newest first
            if survey.id is not None and survey.compass_id is not None:
                unfinished.setdefault(survey.compass_id, []).append(
                    UnfinishedRow(survey.id, survey.compass_id, survey.kind, survey.started)
                )
        compasses: dict[int, list[CompassNode]] = {}
        for compass in outline.compasses:
            node = CompassNode(
                compass,
                tuple(cards.get(compass.key, ())),
                tuple(unfinished.get(compass.key, ())),
            )
            compasses.setdefault(compass.vessel_id or 0, []).append(node)
        return [
            VesselNode(vessel, tuple(compasses.get(vessel.key, ()))) for vessel in outline.vessels
        ]

    def card_context(self, card_id: int) -> IssuedCard:
        """The card with everything a view, the printer or a file needs; DamagedCardError if it fails its check."""
        issued = self.log.issued_card(card_id)
        # refused here, before any view shows it, a printer prints it or a file gets it
        # (a swing that cannot be read, e.g. a reading stored as NaN, came back as damage)
        what = f"card {issued.number} of {issued.card.issued.isoformat()} ({issued.compass.label})"
        check_card(issued.card, what)
        # the printed card states its largest residual deviation against the limit it was issued
        # under; only a card that recorded none (issued before the log kept it, or imported from
        # a file without it) is judged by today's setting, and the printer says so
        recorded = issued.card.residual_tolerance_deg
        limit = recorded if recorded is not None else self.log.setting(RESIDUAL_TOLERANCE_DEG)
        return replace(issued, residual_tolerance_deg=limit)

    def current_card_context(self, compass_id: int) -> IssuedCard | None:
        card = self.log.current_card(compass_id)
        return self.card_context(card.id) if card and card.id is not None else None

    def options(self) -> DisplayOptions:
        return display_options(self.log, self.today)

    def history(self, compass_id: int) -> CardHistory:
        return card_history(
            [card for card in self.log.cards(compass_id) if not card.damage],
            self.today,
            age_limit_days=self.log.setting(CARD_AGE_LIMIT_DAYS),
            drift_tolerance_deg=self.log.setting(DRIFT_TOLERANCE_DEG),
        )

    # --- what the window reads and sets ---------------------------------------------------

    @property
    def folder(self) -> Path:
        """Where the compass log is."""
        return self.log.folder

    def setting(self, setting: Setting[T]) -> T:
        return self.log.setting(setting)

    def set_setting(self, setting: Setting[T], value: T) -> None:
        """Keep a setting (ValueError if it does not fit it, StoreError if it cannot be written)."""
        self.log.set_setting(setting, value)

    def settings(self) -> dict[str, Any]:
        """Every declared setting's value, by key."""
        return {setting.key: self.log.setting(setting) for setting in ALL_SETTINGS}

    def vessel(self, vessel_id: int | None) -> Vessel:
        return self.log.vessel(vessel_id)

    def compass(self, compass_id: int | None) -> Compass:
        return self.log.compass(compass_id)

    def compasses(self, vessel_id: int) -> list[Compass]:
        return self.log.compasses(vessel_id)

    # --- the procedures -----------------------------------------------------------------------

    def unfinished_survey(self, kind: str, compass_id: int) -> tuple[Survey, int] | None:
        """The survey of this kind left open on the compass, with its number of observations."""
        survey = FLOWS[kind].resumable(self.log, compass_id)
        if survey is None or survey.id is None:
            return None
        return survey, len(self.log.observations(survey.id))

    def start_flow(self, kind: str, compass_id: int) -> SurveyFlow:
        """A new survey of this kind (FlowError, with the reason, if it cannot start)."""
        return FLOWS[kind].start(self.log, compass_id)

    def resume_flow(self, kind: str, survey_id: int) -> SurveyFlow:
        return FLOWS[kind].resume(self.log, survey_id)

    def abandon_survey(self, kind: str, survey: Survey) -> None:
        """End an unfinished survey; what was observed stays in the log."""
        FLOWS[kind](self.log, survey).abandon()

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
            Compass(vessel_id, _position(position), maker.strip(), model.strip(), serial.strip())
        )

    def update_compass(
        self, compass_id: int, position: str, maker: str = "", model: str = "", serial: str = ""
    ) -> Compass:
        old = self.log.compass(compass_id)
        return self.log.update_compass(
            replace(old, position=_position(position), maker=maker, model=model, serial=serial)
        )

    def compass_records(self, compass_id: int) -> RecordCount:
        return self.log.compass_records(compass_id)

    def delete_compass(self, compass_id: int, *, with_records: bool = False) -> None:
        self.log.delete_compass(compass_id, with_records=with_records)

    # --- the compass error book -----------------------------------------------------------

    def add_check(self, check: CompassCheck) -> CompassCheck:
        """Write a check into the compass's book; it is on disk when this returns (InputError if refused)."""
        return self.log.add_check(check)

    def checks(self, compass_id: int) -> list[CompassCheck]:
        """Every check of the compass's book, excluded ones too, newest first."""
        return self.log.checks(compass_id)

    def unreadable_checks(self, compass_id: int) -> list[tuple[int, str]]:
        """The checks the log holds for the compass but cannot read as checks: (id, why)."""
        return self.log.unreadable_checks(compass_id)

    def checks_since_card(self, compass_id: int) -> list[CompassCheck]:
        """The checks since the card in force was issued (all of them without a card), newest first.

        A card has a date of issue, not a time: the checks of that whole day
        (UTC) count, since they are the first the card can be judged by.
        """
        card = self.log.current_card(compass_id)
        if card is None:
            return self.log.checks(compass_id)
        return self.log.checks(compass_id, since=_issued_utc(card.issued))

    def set_check_excluded(self, check_id: int, excluded: bool) -> CompassCheck:
        """Leave a check out of the book's estimate, or take it in again; it stays in the book."""
        return self.log.set_check_excluded(check_id, excluded)

    def book_verdict(self, compass_id: int) -> BookVerdict | None:
        """The card in force judged by the checks since it (None without a card).

        The update tolerance is the setting a single-heading update is judged
        by: the book and the update say "the card is off" alike. A card that
        fails its check is refused (DamagedCardError), as every view refuses it.
        """
        from compass_gui.core.book import book_verdict

        context = self.current_card_context(compass_id)
        if context is None:
            return None
        card = context.card
        return book_verdict(
            card.coefficients,
            card.lam,
            self.checks_since_card(compass_id),
            tolerance_deg=self.log.setting(UPDATE_TOLERANCE_DEG),
        )

    def book_history(self, compass_id: int) -> list[tuple[dt.datetime, BookEstimate]]:
        """How the book's estimate of B and C moved since the card in force, oldest first.

        One (time, estimate) for each check since the card that the estimate
        uses (not excluded): the estimate from the checks up to and including
        it, by the same sigma and tolerance as :meth:`book_verdict`, so the
        last is the verdict's. The times at which the book cannot estimate yet
        (GeometryError: too few or too close checks; UnstableCompassError:
        checks no settled compass gives) are left out. To keep it cheap only
        the last 200 checks give a point (each still from every check since
        the card up to it): about a millisecond each. Empty without a card.
        """
        from compass_gui.core.book import estimate_from_checks
        from compass_gui.core.errors import GeometryError, UnstableCompassError

        context = self.current_card_context(compass_id)
        if context is None:
            return []
        card = context.card
        tolerance = self.log.setting(UPDATE_TOLERANCE_DEG)
        checks = self.checks_since_card(compass_id)[::-1]  # oldest first
        last = 200  # points: the last checks' estimates, about a millisecond each
        history: list[tuple[dt.datetime, BookEstimate]] = []
        for index in range(max(len(checks) - last, 0), len(checks)):
            check = checks[index]
            if check.excluded:
                continue  # it changes nothing: the estimate before it stands
            try:
                estimate = estimate_from_checks(
                    card.coefficients, card.lam, checks[: index + 1], tolerance_deg=tolerance
                )
            except (GeometryError, UnstableCompassError):
                continue
            history.append((check.observed, estimate))
        return history

    def update_prefill(self, compass_id: int) -> CompassCheck | None:
        """The check since the card to start a single-heading update from (None: the book has none).

        The newest with a deflector reading and a shore reading, else the
        newest (:func:`compass_gui.survey.update.best_check_for_update`).
        """
        from compass_gui.survey.update import best_check_for_update

        return best_check_for_update(self.checks_since_card(compass_id))

    def book_card(self, compass_id: int) -> Card:
        """A new card from the book (not stored): the card in force with the book's B and C.

        A, D, E, λ, the correctors and the validity stay the card in force's
        (the checks at sea say nothing of them, and the validity is the
        adjuster's to extend); B and C are the book's estimate. Kind
        "update", issued today, with notes naming where it came from. The
        window stores it through the card path when the user confirms.
        InputError when there is no card, or the book cannot estimate B and C
        (the verdict's message says why).
        """
        context = self.current_card_context(compass_id)
        if context is None:
            raise InputError(
                _BOOK, QT_TRANSLATE_NOOP("InputError", "there is no card in force to update")
            )
        verdict = self.book_verdict(compass_id)
        estimate = verdict.estimate if verdict is not None else None
        if verdict is None or estimate is None:
            message = verdict.message if verdict is not None else "no estimate"
            raise InputError(
                _BOOK,
                QT_TRANSLATE_NOOP("InputError", "B and C cannot be estimated: {message}"),
                message=message,
            )
        card = context.card
        used = [c for c in verdict.checks if not c.excluded]  # as the estimate took them
        times = sorted(c.observed for c in used)
        span = (
            f"{times[0].date().isoformat()}–{times[-1].date().isoformat()}"
            if times and times[0].date() != times[-1].date()
            else (times[0].date().isoformat() if times else "")
        )
        ids = ", ".join(str(c.id) for c in sorted(used, key=lambda c: c.id or 0))
        sources = sorted({c.source for c in used})
        # the card's note, in the language of the day it is made (free text, kept as written)
        notes = format_text(
            translate(
                "Workspace",
                "From the compass error book: {checks} of {span} (ids {ids}), B and C re-estimated "
                "(B {b} ± {std_b:.2f}°, C {c} ± {std_c:.2f}°); A, D, E and λ from card {number} "
                "of {issued}.",
            ),
            checks=translate("Workspace", "%n check(s)", None, len(used)),
            span=span,
            ids=ids,
            b=format_deviation(estimate.B_deg, 2),
            std_b=estimate.std_B_deg,
            c=format_deviation(estimate.C_deg, 2),
            std_c=estimate.std_C_deg,
            number=context.number,
            issued=card.issued.isoformat(),
        )
        return replace(
            card,
            id=None,
            issued=self.today,
            kind="update",
            coefficients=estimate.coefficients(card.coefficients),
            observer=self.log.setting(OBSERVER) or card.observer,
            place="at sea (compass error book)",
            notes=notes,
            previous_id=card.id,
            survey_id=None,  # made from the book, not from a survey
            update=None,  # not a single-heading update: the book has its own record, the checks
            conditions=CardConditions(delta_source="; ".join(sources)),
            # the limit in force now, not the old card's: printed on this card for good
            residual_tolerance_deg=self.log.setting(RESIDUAL_TOLERANCE_DEG),
            seal=(),  # a new card: the log seals it with its own tables
            damage="",
        )

    def issue_card(self, card: Card) -> Card:
        """Store a card made in the window from the log's own records (the book's), on its compass.

        The log checks and seals it as every card (add_card); the compass must
        exist. A card that brings no residual tolerance gets the setting's now. A backup follows, as after a finished survey (its failure is
        not the card's: the card is stored, and the backup at the next start
        or survey makes up for it).
        """
        self.log.compass(card.compass_id)  # RecordNotFoundError for a compass deleted meanwhile
        if card.residual_tolerance_deg is None:  # issued now: under the limit in force now
            card = replace(card, residual_tolerance_deg=self.log.setting(RESIDUAL_TOLERANCE_DEG))
        with self.log.transaction():
            stored = self.log.add_card(card)
        with suppress(StoreError, OSError):
            self.log.backup()
        return stored

    # --- files ------------------------------------------------------------------------------

    def import_file(self, path: Path | str) -> ImportResult:
        """Import a card or survey file; InputError (nothing changed) if it is not one."""
        return self.store_import(read_import(path))

    def store_import(self, read: ImportDocument) -> ImportResult:
        """Add what :func:`read_import` read, in one transaction (on the thread that owns the log).

        The same card or survey twice is refused (nothing added); an open
        survey whose saved state a wizard could not resume comes in as ended.
        """
        document, name = read.document, read.name
        known = self.log.already_imported(document)
        if known is not None:
            template = (
                QT_TRANSLATE_NOOP(
                    "InputError", "this card is already in the compass log; nothing was added"
                )
                if isinstance(document, IssuedCard)
                else QT_TRANSLATE_NOOP(
                    "InputError", "this survey is already in the compass log; nothing was added"
                )
            )
            raise InputError(name, template)
        try:
            if isinstance(document, IssuedCard):
                card = self.log.import_card(document)
                compass = self.log.compass(card.compass_id)
                return ImportResult("card", self.log.vessel(compass.vessel_id), compass, card=card)
            note = ""
            if document.survey.status == "open":
                state, note = checked_state(document.survey.kind, document.survey.state)
                survey = replace(document.survey, state=state)
                if note:
                    survey = replace(survey, status="abandoned")
                    note = translate(
                        "Workspace", "it cannot be resumed here, so it was imported as ended: {why}"
                    ).format(why=note)
                document = replace(document, survey=survey)
            survey = self.log.import_survey(document)
            compass = self.log.compass(survey.compass_id)
            return ImportResult(
                "survey", self.log.vessel(compass.vessel_id), compass, survey=survey, note=note
            )
        except CompassError as error:
            raise InputError(name, "{error}", error=error) from None

    def survey_record(self, survey_id: int) -> SurveyRecord:
        """The survey with its observations, for the report or a file."""
        return self.log.survey_record(survey_id)

    def export_card(self, card_id: int, path: Path | str) -> None:
        """Write the card to a file (checked first: a damaged card is never written)."""
        write_json_atomically(Path(path), card_to_document(self.card_context(card_id)))

    def export_survey(self, survey_id: int, path: Path | str) -> None:
        write_json_atomically(Path(path), survey_to_document(self.survey_record(survey_id)))

    def suggested_card_filename(self, card_id: int) -> str:
        context = self.card_context(card_id)
        name = (
            "".join(ch if ch.isalnum() else "-" for ch in context.vessel.name).strip("-")
            or "vessel"
        )
        return f"card-{name}-{context.compass.position}-{context.card.issued.isoformat()}.json"


def _issued_utc(issued: dt.date) -> dt.datetime:
    """The start (UTC) of a card's day of issue: the checks from then on judge it."""
    return dt.datetime.combine(issued, dt.time(0, 0), tzinfo=dt.UTC)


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
