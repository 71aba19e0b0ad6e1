"""One airplane, one model (issue 11, section 3): derivatives from the lattice where the file gives none, with
their sources; the lattice's increments in geometry sweeps; AVL itself as the `--method avl` cross-check."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import run

from stabcli import load_aircraft, modes
from stabcli.core.static import static_stability
from stabcli.sources import swept_geometry

TRAINER = Path("aircraft/avl")


@pytest.fixture(scope="module")
def trainer(tmp_path_factory) -> Path:
    """The example trainer imported from its AVL files: a `lattice` section and no `aero`."""
    out = tmp_path_factory.mktemp("trainer") / "trainer.yaml"
    r = run("import", "avl", str(TRAINER / "trainer.avl"), "--mass", str(TRAINER / "trainer.mass"), "--run",
            str(TRAINER / "trainer.run"), "-o", str(out))  # fmt: skip
    assert r.exit_code == 0, r.stderr
    return out


def test_a_lattice_file_without_aero_gets_its_derivatives_from_the_lattice(trainer):
    """modes, static, sweep, simulate and check all run on it; the output says where the derivatives came from
    and which of AVL's modelling choices are in force."""
    doc = json.loads(run("modes", str(trainer), "-f", "json").stdout)
    assert {m["name"] for m in doc["modes"]} >= {"short_period", "phugoid", "dutch_roll", "roll", "spiral"}
    assert any("vortex lattice" in n for n in doc["notes"]) and any("apparent mass: on" in n for n in doc["notes"])
    static = json.loads(run("static", str(trainer), "-f", "json").stdout)
    assert static["modes_use"] == "derivatives" and static["derivatives"]["static_margin"] > 0
    for args in (("sweep", str(trainer), "--vary", "speed=10:14:3", "-f", "csv"),
                 ("simulate", str(trainer), "--duration", "2", "--input", "elevator:pulse:1deg:0.2s"),
                 ("derivatives", str(trainer), "-f", "csv")):  # fmt: skip
        r = run(*args)
        assert r.exit_code == 0, (args, r.stderr)


def test_frozen_derivatives_give_the_same_modes(trainer, tmp_path):
    """`derivatives -f yaml` prints an `aero:` and `controls:` block; pasted in place of the lattice (with the
    air's apparent mass switched off, which only a lattice model carries) it gives the same roots to the 10
    figures it is written with (rel 1e-8)."""
    text = trainer.read_text(encoding="utf-8").replace("lattice:\n", "lattice:\n  apparent_mass: false\n", 1)
    rigid = tmp_path / "rigid.yaml"
    rigid.write_text(text, encoding="utf-8")
    block = run("derivatives", str(rigid), "-f", "yaml").stdout
    frozen_doc = yaml.safe_load(text)
    del frozen_doc["lattice"]
    frozen_doc.update(yaml.safe_load(block))
    alpha = re.search(r"alpha_deg: (\S+)\` with them", block)  # the trim's axes, which the inertias turn into
    frozen_doc["flight"]["alpha_deg"] = float(alpha.group(1))
    frozen = tmp_path / "frozen.yaml"
    frozen.write_text(yaml.safe_dump(frozen_doc), encoding="utf-8")
    a = {m.name: m.eigenvalue for m in modes(load_aircraft(str(frozen))).modes}
    from stabcli import sources

    b = {m.name: m.eigenvalue for m in modes(sources.resolve(load_aircraft(str(rigid)))).modes}
    assert set(a) == set(b)
    for name in a:
        assert a[name] == pytest.approx(b[name], rel=1e-8), name


def test_avl_itself_gives_the_same_derivatives(trainer):
    """`derivatives --method avl` runs AVL 3.52 through OptVL on the same surfaces: its estimate agrees with the
    built-in lattice's (issue 11: main derivatives within 2 %; measured to round-off, so rel 1e-4 here)."""
    pytest.importorskip("optvl")
    ours = json.loads(run("derivatives", str(trainer), "-f", "json").stdout)["derivatives"]
    r = run("derivatives", str(trainer), "--method", "avl", "-f", "json")
    assert r.exit_code == 0, r.stderr
    avl = json.loads(r.stdout)["derivatives"]
    main = ("CL_alpha", "Cm_alpha", "CL_q", "Cm_q", "CY_beta", "Cl_beta", "Cn_beta", "Cl_p", "Cn_p", "Cl_r",
            "Cn_r", "Cm_de", "Cl_da", "Cn_dr")  # fmt: skip
    by_key = {d["key"]: d for d in avl}
    for d in ours:
        if d["key"] in main:
            assert by_key[d["key"]]["lattice"] == pytest.approx(d["lattice"], rel=1e-4, abs=1e-6), d["key"]


def _points(*args) -> list[dict]:
    r = run("sweep", "aircraft/747.yaml", *args, "-f", "json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    return doc if isinstance(doc, list) else [doc]


def test_a_geometry_sweep_at_the_files_geometry_is_the_file():
    """The lattice's increment is zero at the file's own geometry: the roots of `modes`, exactly."""
    (p,) = _points("--vary", "horizontal_tail.area=136.57:136.57:1")
    ours = {m.name: m.eigenvalue for m in modes(load_aircraft("aircraft/747.yaml")).modes}
    for m in p["modes"]:
        assert complex(*m["eigenvalue"]) == pytest.approx(ours[m["name"]], rel=1e-12)


def test_a_bigger_tail_moves_the_short_period_and_the_neutral_point():
    """Issue 11: a 20 % bigger tail must move Cm_q, Cm_alpha and the short period. The neutral point moves aft
    with tail area: the lattice's shift, which the sweep adds to the file's derivatives, is compared with the
    independent geometry build-up (DATCOM slopes, elliptic-wing downwash 0.449, eta_h 0.9: core.static) of the
    same change: 0.339 m against 0.206 m measured. The models differ in the downwash and dynamic pressure at the
    tail (the lattice, which equals AVL to round-off on this panelling, tests/reference/test_vlm_avl.py, has no
    eta_h and computes its own downwash), so only the direction and a factor of two are asserted; the short
    period stiffens (frequency up by more than 5 %)."""
    ac = load_aircraft("aircraft/747.yaml")
    base, big = _points("--vary", "horizontal_tail.area=136.57:163.884:2")
    c = 8.324
    shift_lattice = (big["static_margin"] - base["static_margin"]) * c
    build_up = [static_stability(swept_geometry(ac.geometry, {"horizontal_tail.area": S})).neutral_point
                for S in (136.57, 163.884)]  # fmt: skip
    shift_build_up = build_up[1] - build_up[0]
    assert shift_build_up > 0 and shift_build_up / 2 < shift_lattice < 2 * shift_build_up
    sp = [next(complex(*m["eigenvalue"]) for m in p["modes"] if m["name"] == "short_period") for p in (base, big)]
    assert abs(sp[1]) > 1.05 * abs(sp[0])


def test_a_bigger_fin_stiffens_the_dutch_roll():
    """Issue 11: a fin-area sweep moves the Dutch roll. At a fixed height a fin of aspect ratio about 1.2 gains
    little side force from more area (slender-surface theory: its lift tends to pi/2 h^2 q alpha, whatever the
    chord). Independent check: the lattice's change of side-force slope, dCY_beta S, against the DATCOM slope of
    the isolated fin at its own aspect ratio h^2/S_F (the lattice has no fuselage end plate),
    -d(a_F S_F): -3.65 against -3.56 m^2 measured, held to 15 %; the yawing moment's change follows at the
    fin's arm, dCn_beta = -dCY_beta l_F / b within 20 % (measured 8 %: the fin's side force acts a little ahead
    of its MAC quarter chord). The Dutch roll's frequency rises with it, and more with fin height."""
    from stabcli import sources
    from stabcli.core.static import datcom_lift_slope

    ac = load_aircraft("aircraft/747.yaml")
    fin = ac.planform.fin
    est = sources.estimate(ac)
    bigger = sources.estimate(ac, [(ac.geometry, ac.planform._replace(fin=fin._replace(area=94.092)))])
    dCY = float(bigger.coefficients["CY_beta"][0] - est.coefficients["CY_beta"])
    dCn = float(bigger.coefficients["Cn_beta"][0] - est.coefficients["Cn_beta"])
    slope = lambda S_F: datcom_lift_slope(fin.span**2 / S_F, math.radians(38.7), 0.7995) * S_F  # noqa: E731
    assert dCY * 511.0 == pytest.approx(-(slope(94.092) - slope(78.41)), rel=0.15)
    assert dCn == pytest.approx(-dCY * (fin.x_ac - ac.geometry.x_cg) / 59.64, rel=0.20)
    w = [next(abs(complex(*m["eigenvalue"])) for m in p["modes"] if m["name"] == "dutch_roll")
         for p in _points("--vary", "vertical_tail.area=78.41:94.092:2")]  # fmt: skip
    h = [next(abs(complex(*m["eigenvalue"])) for m in p["modes"] if m["name"] == "dutch_roll")
         for p in _points("--vary", "vertical_tail.span=9.876:11.851:2")]  # fmt: skip
    assert w[1] > w[0] and h[1] - h[0] > 2 * (w[1] - w[0])


def test_the_derivatives_command_says_where_each_comes_from():
    """The 747's own derivatives are 'given'; its geometry's lattice estimate stands beside them with its
    Gilruth fuselage and downwash-lag parts named; without a fin the note says the lateral estimate lacks it."""
    doc = json.loads(run("derivatives", "aircraft/747.yaml", "-f", "json").stdout)
    rows = {d["key"]: d for d in doc["derivatives"]}
    assert rows["Cm_alpha"]["source"].startswith("given") and rows["Cm_alpha"]["lattice"] < 0
    # the given Cm_alpha is Etkin & Reid's M_w / (f c) = -1.563e5 / (0.5 x 0.3045 x 235.9 x 511 x 8.324)
    assert rows["Cm_alpha"]["value"] == pytest.approx(-1.563e5 / (0.5 * 0.3045 * 235.9 * 511 * 8.324), rel=1e-9)
    assert rows["Cm_de"]["value"] is None and rows["Cm_de"]["lattice"] < 0  # the 747 file gives no controls
    assert doc["lattice"]["neutral_point"] > 34.199
    block = yaml.safe_load(run("derivatives", "aircraft/747.yaml", "-f", "yaml").stdout)
    assert block["aero"]["axes"] == "stability" and np.isclose(block["aero"]["coefficients"]["Cm_alpha"],
                                                                rows["Cm_alpha"]["value"], rtol=1e-9)  # fmt: skip


@pytest.mark.parametrize("file", ["aircraft/navion.yaml", "aircraft/747-cr2144.yaml"])
def test_the_derivatives_of_a_file_without_geometry(file):
    """No geometry, so no lattice estimate: every format prints the file's own derivatives (the table too)."""
    for fmt in ("table", "json", "csv", "yaml", "markdown"):
        r = run("derivatives", file, "-f", fmt)
        assert r.exit_code == 0 and "given" in r.stdout, (fmt, r.stderr)


def test_a_phase_in_the_file_gives_the_category(tmp_path):
    """`qualities: {class: III, phase: CR}` is judged as Category B (MIL-F-8785C Sec. 1.4: cruise)."""
    text = Path("aircraft/747-cr2144.yaml").read_text(encoding="utf-8")
    f = tmp_path / "phase.yaml"
    f.write_text(text.replace("qualities: {class: III, category: B}", "qualities: {class: III, phase: CR}"),
                 encoding="utf-8")  # fmt: skip
    doc = json.loads(run("modes", str(f), "--qualities", "-f", "json").stdout)
    assert doc["qualities"]["category"] == "B" and doc["qualities"]["phase"].upper() == "CR"
