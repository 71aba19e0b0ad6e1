"""Random damage to valid aircraft files: the loader either loads the file or raises InputError with located
problems, never anything else (a traceback would reach the user). Bounded by example count, not time."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from conftest import repo_files
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stabcli import load_aircraft, modes
from stabcli.analysis import static_stability
from stabcli.checking import check
from stabcli.errors import AnalysisError, InputError
from stabcli.trimming import trim

FILES = [*repo_files("aircraft/*.yaml"), "tests/data/jsbsim-b747-linear.yaml"]
JUNK = st.sampled_from(
    ["", "-", "0", "-1e9", "1e400", ".nan", "abc", "[1, 2]", "{a: 1}", "!!binary AA==", ":", "&a 1", "*a",
     "'", '"', "\t", "  x: 1", "null", "true", "1.909e3", "- 5", "<<: {}"]
)  # fmt: skip
KEYS = st.sampled_from(["X_uu", "Ixx", "mass", "axes", "A", "states"])


@st.composite
def damaged(draw):
    lines = Path(draw(st.sampled_from(FILES))).read_text(encoding="utf-8").splitlines()
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        action = draw(st.sampled_from(["delete", "duplicate", "value", "key", "indent", "insert"]))
        line = lines[i]
        if action == "delete":
            del lines[i]
        elif action == "duplicate":
            lines.insert(i, line)
        elif action == "value" and ":" in line:
            lines[i] = line.split(":", 1)[0] + ": " + draw(JUNK)
        elif action == "key" and ":" in line:
            lines[i] = line.replace(line.strip().split(":", 1)[0], draw(KEYS), 1)
        elif action == "indent":
            lines[i] = " " * draw(st.integers(0, 6)) + line.lstrip()
        else:
            lines.insert(i, draw(JUNK))
        if not lines:
            lines = [""]
    return "\n".join(lines) + "\n"


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damaged())
def test_damaged_files_load_or_fail_cleanly(tmp_path, text):
    path = tmp_path / "damaged.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        ac = load_aircraft(str(path))
    except InputError as exc:
        assert exc.problems
        for p in exc.problems:
            assert p.file == str(path) and p.message
        return
    for analyse in (modes, static_stability, trim, check):  # a file that loads must analyse, or say why not
        try:
            analyse(ac)
        except AnalysisError as exc:
            assert str(exc)


@pytest.mark.parametrize("file", FILES)
def test_the_undamaged_files_load(file):
    modes(load_aircraft(file))


# --- extreme but finite numbers ----------------------------------------------------------------------------------
# Every shipped file (aircraft/ and tests/data/) with one to three of its numbers replaced by an extreme but finite
# value, or scaled by a large factor, run through the commands as a user runs them: each outcome is a result
# (exit 0), a failed check (1), a located input error (2) or an analysis that says why it cannot be done (3, an
# `error:` line), never an internal error. The schema's plausible ranges (model/spec.py) keep these values out.
SHIPPED = [*repo_files("aircraft/*.yaml"), *repo_files("tests/data/*.yaml")]
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")
EXTREME = st.sampled_from(["1e300", "-1e300", "1e-320", "-1e-320", "5e-324", "1.7976931348623157e308", "1e-300",
                           "1e15", "-1e15", "1e-15", "0", "-0.0", "2.2250738585072014e-308"])  # fmt: skip
SCALE = st.sampled_from([1e12, 1e6, -1.0, 1e-6, 1e-12, 3e200, 1e-200])
COMMANDS = [("modes",), ("modes", "--approx"), ("static",), ("trim",), ("check",), ("scale", "--factor", "0.1"),
            ("modes", "--class", "III", "--category", "B", "-f", "json"), ("static", "-f", "csv")]  # fmt: skip


@st.composite
def extreme(draw):
    file = draw(st.sampled_from(SHIPPED))
    lines = Path(file).read_text(encoding="utf-8").splitlines()
    spots = [(i, m.start(), m.end()) for i, line in enumerate(lines)
             for m in NUMBER.finditer(line.split("#", 1)[0]) if ":" in line or "[" in line]  # fmt: skip
    for i, a, b in sorted(
        draw(st.lists(st.sampled_from(spots), min_size=1, max_size=3, unique=True)), reverse=True
    ):
        number = lines[i][a:b]
        new = draw(EXTREME) if draw(st.booleans()) else repr(float(number) * draw(SCALE))
        lines[i] = lines[i][:a] + new + lines[i][b:]
    return file, "\n".join(lines) + "\n", draw(st.sampled_from(COMMANDS))


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(extreme())
def test_extreme_numbers_never_reach_the_numerics(tmp_path, case):
    from conftest import run

    file, text, command = case
    path = tmp_path / Path(file).name
    path.write_text(text, encoding="utf-8")
    r = run(command[0], str(path), *command[1:])
    assert r.exception is None or isinstance(r.exception, SystemExit), (file, command, repr(r.exception))
    assert r.exit_code in (0, 1, 2, 3), (file, command, r.exit_code, r.stderr)
    if r.exit_code in (2, 3):
        lines = r.stderr.splitlines()  # warnings (plausibility) may come first; then the error
        assert any(x.startswith("error: ") for x in lines) and r.stdout == "", (file, command, r.stderr)
        assert "internal error" not in r.stderr
    if r.exit_code == 0 and "-f" in command and "json" in command:
        json.loads(r.stdout)  # valid JSON: no NaN, no Infinity
