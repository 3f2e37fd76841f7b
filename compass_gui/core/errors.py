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

from collections.abc import Mapping

from compass_gui.core.i18n import QT_TRANSLATE_NOOP, format_mapping, translate

__all__ = [
    "QT_TRANSLATE_NOOP",
    "CompassError",
    "GeometryError",
    "InputError",
    "Text",
    "UnstableCompassError",
    "english_text",
    "error_text",
    "in_language",
    "message_of",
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
        super().__init__(english_text(template, values))

    def translated(self) -> str:
        """The message in the installed language (see :mod:`compass_gui.core.i18n`)."""
        return in_language(self.template, self.values)


class InputError(CompassError):
    """A value a person or a file gave cannot be used.

    ``field`` names the input (``"deviation"``, ``"observations[3].compass"``)
    so the message can point at it.
    """

    def __init__(self, field: str, message: str, /, **values: object) -> None:
        self.field = field
        self.template = message
        self.values = values
        self.message = english_text(message, values)
        ValueError.__init__(self, f"{field}: {self.message}" if field else self.message)

    def translated_message(self) -> str:
        """The message without the field's name, in the installed language."""
        return in_language(self.template, self.values)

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


def english_text(template: str, values: Mapping[str, object]) -> str:
    """The template with its values, in English (as ``str()`` of an error says it)."""
    return template.format(**values) if values else template


def _valuein_language(value: object) -> object:
    """A value as it is shown: an error or a :class:`Text` translated, a marked text translated."""
    translated = getattr(value, "translated", None)
    if callable(translated):
        text = translated()
        if isinstance(text, str):
            return text
    if isinstance(value, str) and value:
        return translate(ERROR_CONTEXT, value)  # a marked example, say; other text as it is
    return value


def in_language(template: str, values: Mapping[str, object]) -> str:
    """The template translated in the context "InputError", its values (translated too) put in."""
    text = translate(ERROR_CONTEXT, template)
    if not values:
        return text
    shown = {name: _valuein_language(value) for name, value in values.items()}
    try:
        return format_mapping(text, shown)
    except (KeyError, IndexError, ValueError):  # a translation that lost a placeholder
        return format_mapping(template, shown)


class Text:
    """A template marked ``QT_TRANSLATE_NOOP("InputError", ...)`` and its values, kept to be shown
    (the reason inside another message, say).

    ``str()`` is the English text; :meth:`translated` the installed language.
    """

    __slots__ = ("template", "values")

    def __init__(self, template: str, /, **values: object) -> None:
        self.template = template
        self.values = values

    def __str__(self) -> str:
        return english_text(self.template, self.values)

    def __repr__(self) -> str:
        return f"Text({str(self)!r})"

    def __format__(self, spec: str) -> str:
        return format(str(self), spec)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Text):
            return (self.template, self.values) == (other.template, other.values)
        return NotImplemented

    def __hash__(self) -> int:
        return hash(self.template)

    def __contains__(self, text: str) -> bool:
        return text in str(self)

    def translated(self) -> str:
        return in_language(self.template, self.values)


def message_of(error: InputError) -> Text:
    """The error's message without its field, kept to be said in English or translated."""
    return Text(error.template, **error.values)


def error_text(error: BaseException) -> str:
    """What to show the user of ``error``: translated if it is one of ours, else as it says."""
    translated = getattr(error, "translated", None)
    if callable(translated):
        text = translated()
        if isinstance(text, str):
            return text
    return str(error)
