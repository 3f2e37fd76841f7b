"""The errors of the log and the procedures, translated where they are shown.

:mod:`compass_gui.core.errors` gives CompassError and InputError a template
and its values; the errors of the log and the procedures are no
CompassErrors (they are sqlite3 errors, RuntimeErrors, LookupErrors), so
:class:`Translatable` gives them the same: ``template`` and ``values``,
``str()`` the English text, :meth:`Translatable.translated` the installed
language (``error_text(error)`` calls it). A value may itself be translatable
(an error, a :class:`~compass_gui.core.errors.Text`).
"""

from __future__ import annotations

from collections.abc import Mapping

from compass_gui.core.errors import Text, english_text, in_language, message_of

__all__ = [
    "Text",
    "Translatable",
    "english_text",
    "in_language",
    "message_of",
]


class Translatable:
    """A mixin for an exception: its message is a template and values, translated where shown.

    Call :meth:`_words` in ``__init__`` and give the exception its English
    text: ``super().__init__(self._words(template, values))``.
    """

    template: str = ""
    values: Mapping[str, object] = {}

    def _words(self, template: str, values: Mapping[str, object]) -> str:
        self.template = template
        self.values = dict(values)
        return english_text(template, self.values)

    def translated(self) -> str:
        """The message in the installed language (see :mod:`compass_gui.core.i18n`)."""
        if not self.template:
            return str(self)
        return in_language(self.template, self.values)
