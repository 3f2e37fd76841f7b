"""The path-aware JSON reader: what json would let through is refused, with its place."""

from __future__ import annotations

import pytest

from compass_gui.core import InputError
from compass_gui.core.json_fields import loads


def test_loads_refuses_nan_and_reports_syntax_errors_with_place() -> None:
    with pytest.raises(InputError, match="NaN is not a number"):
        loads('{"a": NaN}')
    with pytest.raises(InputError, match="line 2, column 1"):
        loads('{"a": 1,\n}')
    with pytest.raises(InputError, match="not text"):
        loads(b"\xff\xfe\x00")
    assert loads(b'\xef\xbb\xbf{"a": 1}') == {"a": 1}  # a BOM from Windows editors


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('{"a": 1e400}', "a: the number is too large"),
        ('{"a": [1, ' + "9" * 400 + "]}", r"a\[1\]: a number of 400 digits"),
        ('{"a": ' + "1" * 5000 + "}", "a: a number of 5000 digits"),
        ('{"c": {"A": 1, "A": 2}}', "duplicate key 'A' in c"),
    ],
)
def test_loads_refuses_overflow_and_duplicate_keys(text: str, message: str) -> None:
    with pytest.raises(InputError, match=message):
        loads(text)
