"""12- and 13-state linear models exported by another tool (JSBSim 1.3.3 FGLinearization, tests/data/).

Each fixture's header says how it was generated and which root is which mode, judged there from the matrix's
participation factors and scaled eigenvectors (computed from the JSBSim matrix, not published data). These tests
check that `stabcli modes` names every root of such a coupled model, the extra ones included, and never gives
a textbook name to a root that does not deserve it."""

from __future__ import annotations

import numpy as np
import pytest

from stabcli import load_aircraft, modes

CASES = {
    "tests/data/jsbsim-b747-linear.yaml": {
        "short_period": -0.4375876 + 1.182222j,
        "phugoid": -0.01519937 + 0.05158382j,
        "height": -0.01712212,
        "dutch_roll": -0.2709779 + 0.8838663j,
        "roll": -0.8112599,
        "spiral": -0.02261342,
        "heading": 0.0,
        "position_1": 0.0,
        "position_2": 0.0,
    },
    "tests/data/jsbsim-c172x-linear.yaml": {
        "short_period": -3.993348 + 4.487378j,
        "phugoid": -0.02677169 + 0.2256676j,
        "height": -0.004847654,
        "roll": -4.488575,
        "dutch_roll": -0.3267690 + 2.077941j,
        "spiral": -0.02149498,
        "heading": -9.345271e-4,
        "position_1": 0.0,
        "position_2": 0.0,
        "engine": None,  # Rpm0: JSBSim's engine speed state, decoupled numerical noise near 0
    },
}


@pytest.mark.parametrize("file", list(CASES))
def test_every_root_of_a_jsbsim_model_is_named(file):
    result = modes(load_aircraft(file))
    found = {m.name: m for m in result.modes}
    assert set(found) == set(CASES[file])
    A = result.systems[0].A
    assert sum(1 if m.eigenvalue.imag == 0 else 2 for m in result.modes) == A.shape[0]
    for name, root in CASES[file].items():
        if root is None:
            continue
        # the roots in the headers are numpy's eigvals of the same matrix printed to 7 figures (a cross-check of
        # stabcli's eigen-solution; the names are the independent part): rel 1e-6; abs 1e-6 for the ~0 roots
        assert found[name].eigenvalue == pytest.approx(root, rel=1e-6, abs=1e-6), name


def test_numerical_double_zero_is_not_an_oscillation():
    """In the 747 model Psi and Longitude form a near-Jordan block whose double zero rounding splits into a
    ~1e-8 complex pair; it must come out as two zero roots, not as an oscillation with a period of years.
    Measured |s|: 1.04e-8 for that pair and 1.16e-7 for the third zero root; the smallest real root is the
    height mode's 0.0171 1/s. The count threshold 2e-7 sits just above the third zero root (it cannot be lower)
    and five orders of magnitude below the height mode."""
    result = modes(load_aircraft("tests/data/jsbsim-b747-linear.yaml"))
    zeros = [m for m in result.modes if m.omega_n == 0]
    assert len(zeros) == 3 and all(m.period is None for m in zeros)
    w = np.linalg.eigvals(result.systems[0].A)
    assert (np.abs(w) < 2e-7).sum() == 3
