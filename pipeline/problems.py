"""One problem of a config: the key it concerns and the sentence that names value and range."""

from __future__ import annotations

from typing import NamedTuple


class Problem(NamedTuple):
    key: str
    text: str
