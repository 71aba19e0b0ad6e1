"""The importers' number writer: every YAML reader must take what they write for a float."""

from __future__ import annotations

import pytest
import yaml

from stabcli.importers import yaml_number


@pytest.mark.parametrize(
    ("x", "digits", "text"),
    [(1e-05, None, "1.0e-05"), (1e-05, 10, "1.0e-05"), (3.0, None, "3.0"), (3.0, 10, "3.0"),
     (-14.25802, 10, "-14.25802"), (2.5e20, None, "2.5e+20"), (1 / 3, 10, "0.3333333333"), (1e22, 10, "1.0e+22")],
)  # fmt: skip
def test_written_numbers_read_back_as_floats_in_yaml_1_1(x, digits, text):
    """PyYAML follows YAML 1.1, whose float needs a dot in the mantissa: '1e-05' loads as a string."""
    assert yaml_number(x, digits) == text
    assert isinstance(yaml.safe_load(text), float) and yaml.safe_load(text) == pytest.approx(x, rel=1e-9)
    assert isinstance(yaml.safe_load("1e-05"), str)  # the trap itself


def test_non_finite_numbers_are_refused():
    for x in (float("inf"), float("nan")):
        with pytest.raises(ValueError, match="non-finite"):
            yaml_number(x)
