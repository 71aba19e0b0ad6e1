"""Importers: other tools' files and models -> stabcli aircraft files."""

from __future__ import annotations

import math


def yaml_number(x: float, digits: int | None = None) -> str:
    """x as YAML text that every reader takes for a float: ``digits`` significant digits, or by default the
    shortest text that reads back to the same float, with a dot in the mantissa (YAML 1.1 reads 1e-05 as a
    string and 1.0e-05 as a number; 3 becomes 3.0). Raises ValueError for inf and nan."""
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"cannot write the non-finite number {x!r}")
    text = repr(x) if digits is None else f"{x:.{digits}g}"
    mantissa, e, exponent = text.partition("e")
    if "." not in mantissa and mantissa not in ("inf", "nan"):
        mantissa += ".0"
    return mantissa + e + exponent
