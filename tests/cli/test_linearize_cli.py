"""`stabcli linearize`: the nonlinear 6-DOF model, linearized numerically, against the analytic linear model."""

from __future__ import annotations

import json

import pytest
from conftest import run
from test_modes_cli import MODE_KEYS


@pytest.mark.parametrize("file", ["aircraft/747.yaml", "aircraft/747-cr2144.yaml"])
def test_linearize_agrees_with_the_analytic_model(file):
    """Issue 4: for the 747 files the two agree to 1e-4 relative or better; the modes are in the JSON form of
    `stabcli modes`, with the matrices and the agreement between step sizes. The reference state is an
    equilibrium by construction: its residual is round-off (measured 0 and 1.7e-16 g; asserted 1e-9 g)."""
    r = run("linearize", file, "-f", "json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    exact = {
        m["name"]: complex(*m["eigenvalue"]) for m in json.loads(run("modes", file, "-f", "json").stdout)["modes"]
    }
    assert all(list(m) == MODE_KEYS for m in doc["modes"])
    for m in doc["modes"]:
        assert complex(*m["eigenvalue"]) == pytest.approx(exact[m["name"]], rel=1e-4)
    assert max(doc["difference_from_analytic"].values()) < 1e-4
    assert doc["matrices"]["longitudinal"]["states"] == ["u", "w", "q", "theta"]
    assert len(doc["step_agreement"]) == len(doc["steps"]) - 1 and doc["equilibrium_residual"] < 1e-9


def test_linearize_table():
    r = run("linearize", "aircraft/747.yaml")
    assert r.exit_code == 0 and "central differences" in r.stdout and "short_period" in r.stdout
