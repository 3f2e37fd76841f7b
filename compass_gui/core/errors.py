"""The errors the core raises: each names what is wrong and what to do.

Every error is a ``ValueError`` so callers that only care about "bad input"
can catch one thing; the subclasses let the GUI and the CLI tell them apart.

Each message is written as a template marked for translation, with its
values given apart, so that the GUI can show it in the user's language with
the language's decimal separator (:func:`error_text`)::

    raise InputError(
        QT_TRANSLATE_NOOP("InputField", "deviation"),
        QT_TRANSLATE_NOOP("InputError", "{value:g}° is beyond ±{limit:g}°"),
        value=value, limit=limit,
    )

``str(error)`` is the English text, for compass-cli and the logs.
"""

from __future__ import annotations

from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_mapping, translate

__all__ = [
    "QT_TRANSLATE_NOOP",
    "CompassError",
    "GeometryError",
    "InputError",
    "UnstableCompassError",
    "error_text",
]

# The contexts every error message and field name is translated in.
ERROR_CONTEXT = "InputError"
FIELD_CONTEXT = "InputField"


class CompassError(ValueError):
    """Base of every error the calculation core raises on bad input.

    ``CompassError(template, **values)``: the template is a ``str.format``
    text marked with ``QT_TRANSLATE_NOOP("InputError", ...)``.
    """

    def __init__(self, template: str = "", /, **values: object) -> None:
        self.template = template
        self.values = values
        super().__init__(_english(template, values))

    def translated(self) -> str:
        """The message in the installed language (see :mod:`compass_gui.core.i18n`)."""
        return _in_language(self.template, self.values)


class InputError(CompassError):
    """A value a person or a file gave cannot be used.

    ``field`` names the input (``"deviation"``, ``"observations[3].compass"``)
    so the message can point at it.
    """

    def __init__(self, field: str, message: str, /, **values: object) -> None:
        self.field = field
        self.template = message
        self.values = values
        self.message = _english(message, values)
        ValueError.__init__(self, f"{field}: {self.message}" if field else self.message)

    def translated_message(self) -> str:
        """The message without the field's name, in the installed language."""
        return _in_language(self.template, self.values)

    def translated(self) -> str:
        message = self.translated_message()
        if not self.field:
            return message
        return f"{translate(FIELD_CONTEXT, self.field)}: {message}"

    def with_field(self, field: str) -> InputError:
        """The same message said of another field (raise it ``from None``)."""
        return InputError(field, self.template, **self.values)


class UnstableCompassError(CompassError):
    """Coefficients for which no compass could settle on every heading.

    With such coefficients the compass heading does not increase steadily with
    the magnetic heading (or the directive force vanishes on some heading):
    the needle would swing to another heading or spin, so no deviation exists.
    """


class GeometryError(CompassError):
    """The observed headings cannot determine the unknowns."""


def _english(template: str, values: dict[str, object]) -> str:
    return template.format(**values) if values else template


def _in_language(template: str, values: dict[str, object]) -> str:
    text = translate(ERROR_CONTEXT, template)
    if not values:
        return text
    try:
        return format_mapping(text, values)
    except (KeyError, IndexError, ValueError):  # a translation that lost a placeholder
        return format_mapping(template, values)


def error_text(error: BaseException) -> str:
    """What to show the user of ``error``: translated if it is one of ours, else as it says."""
    translated = getattr(error, "translated", None)
    if callable(translated):
        text = translated()
        if isinstance(text, str):
            return text
    return str(error)
