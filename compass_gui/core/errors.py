"""The errors the core raises: each names what is wrong and what to do.

Every error is a ``ValueError`` so callers that only care about "bad input"
can catch one thing; the subclasses let the GUI and the CLI tell them apart.
"""

from __future__ import annotations


class CompassError(ValueError):
    """Base of every error the calculation core raises on bad input."""


class InputError(CompassError):
    """A value a person or a file gave cannot be used.

    ``field`` names the input (``"deviation"``, ``"observations[3].compass"``)
    so the message can point at it.
    """

    def __init__(self, field: str, message: str) -> None:
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}" if field else message)


class UnstableCompassError(CompassError):
    """Coefficients for which no compass could settle on every heading.

    With such coefficients the compass heading does not increase steadily with
    the magnetic heading (or the directive force vanishes on some heading):
    the needle would swing to another heading or spin, so no deviation exists.
    """


class GeometryError(CompassError):
    """The observed headings cannot determine the unknowns."""
