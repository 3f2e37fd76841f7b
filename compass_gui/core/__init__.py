"""The calculation core: what the program can compute, with numpy and the standard library only.

This is the table of contents; import from here.

Angles and entry
    parse_heading, parse_deviation, parse_signed_angle, format_heading, format_deviation
The exact model (eqs. 1, 4) and tables both ways
    DeviationModel, DeviationTable, table_headings
Coefficients in three forms
    ExactCoefficients, ApproximateCoefficients, classical_eight, ShieldingConstants
Fitting a swing (any headings; with forces, λ too)
    Observation, fit_swing, SwingFit
λ from deflector readings
    fit_lambda, LambdaFit, shore_reading
The single-heading update of B and C (eqs. 2–12)
    single_heading_update, UpdateResult
Error analysis (eqs. 16–18) and its Monte Carlo check
    InstrumentErrors, update_errors, monte_carlo_update_errors
Where δ comes from
    from_transit, from_distant_object, from_gyro, from_gnss, direct
A ship by Poisson's equations
    Ship
"""

from compass_gui.core.accuracy import (
    InstrumentErrors,
    UpdateErrors,
    monte_carlo_update_errors,
    update_errors,
)
from compass_gui.core.angles import (
    format_deviation,
    format_heading,
    parse_deviation,
    parse_heading,
    parse_signed_angle,
    wrap180,
    wrap360,
)
from compass_gui.core.coefficients import (
    COEFFICIENT_NAMES,
    EIGHT_HEADINGS,
    ApproximateCoefficients,
    ExactCoefficients,
    ShieldingConstants,
    classical_eight,
    exact_from_poisson,
)
from compass_gui.core.errors import CompassError, GeometryError, InputError, UnstableCompassError
from compass_gui.core.model import DeviationModel, DeviationTable, force_bracket, table_headings
from compass_gui.core.reductions import (
    Reduction,
    direct,
    from_distant_object,
    from_gnss,
    from_gyro,
    from_transit,
)
from compass_gui.core.shielding import LAMBDA_REQUIRED_REL, LambdaFit, fit_lambda, shore_reading
from compass_gui.core.simulator import Ship, ShipReadings
from compass_gui.core.single import UpdateResult, single_heading_update
from compass_gui.core.swing import Observation, Residual, SwingFit, fit_swing

__all__ = [
    "COEFFICIENT_NAMES",
    "EIGHT_HEADINGS",
    "LAMBDA_REQUIRED_REL",
    "ApproximateCoefficients",
    "CompassError",
    "DeviationModel",
    "DeviationTable",
    "ExactCoefficients",
    "GeometryError",
    "InputError",
    "InstrumentErrors",
    "LambdaFit",
    "Observation",
    "Reduction",
    "Residual",
    "ShieldingConstants",
    "Ship",
    "ShipReadings",
    "SwingFit",
    "UnstableCompassError",
    "UpdateErrors",
    "UpdateResult",
    "classical_eight",
    "direct",
    "exact_from_poisson",
    "fit_lambda",
    "fit_swing",
    "force_bracket",
    "format_deviation",
    "format_heading",
    "from_distant_object",
    "from_gnss",
    "from_gyro",
    "from_transit",
    "monte_carlo_update_errors",
    "parse_deviation",
    "parse_heading",
    "parse_signed_angle",
    "shore_reading",
    "single_heading_update",
    "table_headings",
    "update_errors",
    "wrap180",
    "wrap360",
]
