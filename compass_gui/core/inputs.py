"""The readers of the documents ``compass-cli`` takes: a card's model, observations, shore readings, errors.

Each reads a :class:`~compass_gui.core.json_fields.Field` and refuses a bad
value at its path. Coefficient objects are ``{"A": …, "B": …, "C": …, "D": …,
"E": …}`` in degrees: exact coefficients ×180/π under ``"coefficients"``,
approximate ones (harmonics of an old card) under ``"harmonics"``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from compass_gui.core.accuracy import InstrumentErrors
from compass_gui.core.angles import format_heading, heading_value
from compass_gui.core.coefficients import (
    COEFFICIENT_NAMES,
    ApproximateCoefficients,
    ExactCoefficients,
)
from compass_gui.core.errors import CompassError, InputError
from compass_gui.core.i18n import QT_TRANSLATE_NOOP
from compass_gui.core.json_fields import Field
from compass_gui.core.model import DeviationModel
from compass_gui.core.shielding import ShoreReading, shore_reading
from compass_gui.core.swing import Observation, fit_swing

__all__ = [
    "MAX_COEFFICIENT_DEG",
    "OldTableDeparture",
    "old_table_departure",
    "read_approximate",
    "read_exact",
    "read_force",
    "read_instrument_errors",
    "read_lambda",
    "read_model",
    "read_observations",
    "read_shore",
    "read_shore_values",
    "read_table",
]


# No compass settles with a coefficient anywhere near this (B = 70° already spins it).
MAX_COEFFICIENT_DEG = 180.0


def _coefficient_values(field: Field) -> dict[str, float]:
    values = {}
    for name in COEFFICIENT_NAMES:
        sub = field[name]
        value = sub.number("2.5")
        if abs(value) > MAX_COEFFICIENT_DEG:
            raise sub.error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value:g}° is not a deviation coefficient (they lie within ±{limit:g}°); "
                    "write degrees, like 2.5",
                ),
                value=value,
                limit=MAX_COEFFICIENT_DEG,
            )
        values[name] = value
    return values


def read_exact(field: Field) -> ExactCoefficients:
    """``{"A": …, …, "E": …}``, exact coefficients in degrees."""
    return ExactCoefficients.from_degrees(**_coefficient_values(field))


def read_approximate(field: Field) -> ApproximateCoefficients:
    """``{"A": …, …, "E": …}``, approximate coefficients (harmonics) in degrees."""
    return ApproximateCoefficients.from_mapping(_coefficient_values(field))


def read_lambda(field: Field) -> float:
    """λ, the shielding coefficient: a number in (0, 2), near 0.7–1.0 aboard real ships."""
    value = field.number("0.87")
    if value <= 0.0:
        raise field.error(
            QT_TRANSLATE_NOOP("InputError", "λ must be positive, got {value:g}"), value=value
        )
    if value >= 2.0:
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError", "λ = {value:g} is not a shielding coefficient (they lie near 0.7–1.0)"
            ),
            value=value,
        )
    return value


# A deflector reads in its own units (divisions, μT, nT): anything up to this is a reading.
MAX_FORCE = 1e7
# A deviation's a-priori error beyond this is no measurement error.
MAX_DEVIATION_SIGMA_DEG = 10.0


def read_force(field: Field, example: str = "41.5") -> float:
    """A deflector reading: positive, at most 10⁷ (in whatever units the deflector reads)."""
    value = field.positive(example)
    if value > MAX_FORCE:
        raise field.error(
            QT_TRANSLATE_NOOP(
                "InputError",
                "{value:g} is not a deflector reading (at most {limit:g}); write it like {example}",
            ),
            value=value,
            limit=MAX_FORCE,
            example=example,
        )
    return value


HARMONICS_AGREEMENT_DEG = 0.01  # the export writes full precision
TABLE_AGREEMENT_DEG = 0.05
OLD_TABLE_WARNING_DEG = 0.5


def read_model(doc: Field) -> DeviationModel:
    """The compass model of a card: exact coefficients, or an old card's harmonics or table.

    ``"coefficients"`` (exact, degrees), else ``"harmonics"`` (approximate,
    degrees), else ``"table"`` (an old card's deviations:
    ``[{"compass": …, "deviation": …}, …]``), which is fitted. Harmonics or a
    table given beside the coefficients must agree with them.
    """
    try:
        if doc.has("coefficients"):
            model = DeviationModel(read_exact(doc["coefficients"]))
            if doc.has("harmonics"):
                _check_harmonics(doc["harmonics"], model)
            if doc.has("table"):
                _check_table(doc["table"], model)
            return model
        if doc.has("harmonics"):
            return DeviationModel.from_harmonics(read_approximate(doc["harmonics"]))
        if doc.has("table"):
            table = doc["table"]
            try:
                return fit_swing(read_table(table)).model
            except InputError:
                raise
            except CompassError as error:
                raise table.error(error.template, **error.values) from None
    except InputError:
        raise
    except CompassError as error:
        raise doc.error(error.template, **error.values) from None
    raise doc.error(
        QT_TRANSLATE_NOOP(
            "InputError", 'needs "coefficients" (or an old card\'s "harmonics" or "table")'
        )
    )


def read_table(field: Field) -> list[Observation]:
    """An old card's table: ``[{"compass": …, "deviation": …}, …]``."""
    return read_observations(field, deviation=True, force=False)


def _check_harmonics(field: Field, model: DeviationModel) -> None:
    given = read_approximate(field).as_dict()
    computed = model.harmonics().as_dict()
    for name in COEFFICIENT_NAMES:
        if abs(given[name] - computed[name]) > HARMONICS_AGREEMENT_DEG:
            raise field[name].error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{given:+.3f}° contradicts the coefficients, whose harmonic {name} is "
                    "{computed:+.3f}°; give one of them, or export the card again",
                ),
                given=given[name],
                name=name,
                computed=computed[name],
            )


def _check_table(field: Field, model: DeviationModel) -> None:
    rows = read_table(field)
    computed, _ = model.deviation_by_compass(np.array([o.compass_deg for o in rows]))
    for index, (row, value) in enumerate(zip(rows, computed.tolist(), strict=True)):
        assert row.deviation_deg is not None
        if abs(row.deviation_deg - value) > TABLE_AGREEMENT_DEG:
            raise InputError(
                f"{field.path}[{index}].deviation",
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{deviation:+.2f}° on {heading:05.1f}° contradicts the "
                    "coefficients, which give {computed:+.2f}° there; give one of them",
                ),
                deviation=row.deviation_deg,
                heading=heading_value(row.compass_deg),
                computed=value,
            )


@dataclass(frozen=True)
class OldTableDeparture:
    """How far an old card's table departs from the deviation curve fitted to it."""

    largest_deg: float  # signed: table − curve, the largest in size
    compass_deg: float  # the compass heading where it is
    warning: str | None  # set when the departure is beyond OLD_TABLE_WARNING_DEG


def old_table_departure(table: Sequence[Observation], model: DeviationModel) -> OldTableDeparture:
    """The largest difference between an old table and the exact curve fitted to it."""
    rows = [o for o in table if o.deviation_deg is not None]
    if not rows:
        return OldTableDeparture(0.0, 0.0, None)
    computed, _ = model.deviation_by_compass(np.array([o.compass_deg for o in rows]))
    differences = [
        float(o.deviation_deg) - value  # type: ignore[arg-type]
        for o, value in zip(rows, computed.tolist(), strict=True)
    ]
    index = max(range(len(rows)), key=lambda i: abs(differences[i]))
    largest, where = differences[index] + 0.0, rows[index].compass_deg
    warning = None
    if abs(largest) > OLD_TABLE_WARNING_DEG:
        warning = (
            f"the old table departs from a deviation curve by up to {abs(largest):.1f}° at "
            f"{format_heading(where)}: check it"
        )
    return OldTableDeparture(largest, where, warning)


def read_observations(field: Field, *, deviation: bool, force: bool) -> list[Observation]:
    """A list of ``{"compass", "deviation", "force"}``; ``deviation``/``force`` say which are required."""
    observations = []
    for item in field.items():
        compass = item["compass"].heading()
        dev = item["deviation"].deviation() if deviation or item.has("deviation") else None
        reading = read_force(item["force"]) if force or item.has("force") else None
        observations.append(Observation(compass, dev, reading))
    if not observations:
        raise field.error(QT_TRANSLATE_NOOP("InputError", "has no observations"))
    return observations


def read_shore(field: Field) -> ShoreReading:
    """The shore reading: one number, or a list of readings to be averaged."""
    return shore_reading(read_shore_values(field), field.path)


def read_shore_values(field: Field) -> list[float]:
    """The shore readings as numbers: one, or a list (``["44,8", 45]`` reads 44.8 and 45)."""
    if isinstance(field.value, list):
        values = [read_force(item, "42.0") for item in field.items()]
        if not values:
            raise field.error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "needs at least one reading of the deflector ashore, like [44.5, 44.3]",
                )
            )
        return values
    return [read_force(field, "42.0")]


def read_instrument_errors(field: Field | None) -> InstrumentErrors:
    """``{"deviation" (deg), "force", "shore_force", "lambda" (relative)}``, each optional."""
    if field is None:
        return InstrumentErrors()
    defaults = InstrumentErrors()
    values = {
        "deviation_deg": ("deviation", defaults.deviation_deg),
        "force_rel": ("force", defaults.force_rel),
        "shore_rel": ("shore_force", defaults.shore_rel),
        "lambda_rel": ("lambda", defaults.lambda_rel),
    }
    read: dict[str, float] = {}
    for attribute, (key, default) in values.items():
        sub = field.get(key)
        if sub is None:
            read[attribute] = default
            continue
        number = sub.number("0.01")
        if number < 0.0:
            raise sub.error(
                QT_TRANSLATE_NOOP("InputError", "an error must be ≥ 0, got {value:g}"), value=number
            )
        if attribute == "deviation_deg" and number > MAX_DEVIATION_SIGMA_DEG:
            raise sub.error(
                QT_TRANSLATE_NOOP(
                    "InputError",
                    "{value:g}° is not the error of a deviation reading (at most "
                    "{limit:g}°); write it like 0.5",
                ),
                value=number,
                limit=MAX_DEVIATION_SIGMA_DEG,
            )
        if attribute != "deviation_deg" and number >= 0.5:
            raise sub.error(
                QT_TRANSLATE_NOOP(
                    "InputError", "{value:g} is not a relative error (write 1 % as 0.01)"
                ),
                value=number,
            )
        read[attribute] = number
    return InstrumentErrors(**read)
