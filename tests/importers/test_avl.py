"""AVL importer: ST output and .mass parsing, conventions, and the end-to-end stabcli file.

Test files (tests/data/avl, see its README.md):
* vtol.st, vtol.mass: a real AVL 3.3x run, copied verbatim from bernhardpg/vtol-system-identification
  (avl_model/avl_outputs/stability_derivatives, avl_model/avl_model/vtol.mass); its vtol.run gives V = 21 m/s and
  AVL's own mass listing, its avl_model/avl_outputs/state_space_matrix AVL's own linear model.
* supergee.mass: the sample file of avl_doc.txt, "Mass Input File -- xxx.mass" (AVL 3.30 User Primer), whose
  "Run Case File Contents" section lists the mass, c.g. and inertias AVL computes from it.
* uav-d01.st (d01 suffixes, Zref touching "="), glider-d1.st (d1 suffixes, no spiral line, no Xnp) and
  glider.mass (* and + lines): written by hand in the layout of aoutput.f's FORMAT statements (OUTTOT, DERMATS).
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

import stabcli
from stabcli.errors import InputError
from stabcli.importers.avl import AvlError, parse_mass, parse_st, to_yaml

DATA = Path(__file__).resolve().parents[1] / "data" / "avl"
# a mass section typed in by hand, for the files imported without a .mass file
MASS_BY_HAND = "mass: {mass: 20.0, inertia: {Ixx: 2.0, Iyy: 3.0, Izz: 4.5, Ixz: 0.1}}\n# (not available"


def with_mass(yaml_text: str) -> str:
    """An imported file without a .mass file, completed with MASS_BY_HAND where the importer left a note."""
    return yaml_text.replace("# mass:    (not available", MASS_BY_HAND)


def text(name: str) -> str:
    return (DATA / name).read_text(encoding="utf-8")


def st(name: str) -> dict:
    return parse_st(text(name), name)


def line_of(body: str, needle: str) -> int:
    """1-based number of the first line containing ``needle``."""
    return next(i + 1 for i, line in enumerate(body.splitlines()) if needle in line)


def flat(yaml_text: str) -> str:
    """The comments and text as one line of words (comment lines wrap at 110 characters)."""
    return " ".join(yaml_text.replace("#", " ").split())


def load(tmp_path, yaml_text: str, name: str = "avl.yaml"):
    path = tmp_path / name
    path.write_text(yaml_text, encoding="utf-8")
    return stabcli.load_aircraft(str(path))


# --- parse_st -----------------------------------------------------------------------------------------------
def test_real_sample_values_and_controls():
    s = st("vtol.st")
    v = s["values"]
    assert s["axes"] == "standard"
    assert s["run_case"] == "cruise" and s["configuration"] == "VTOL"
    assert (v["Sref"], v["Cref"], v["Bref"], v["Xref"]) == (0.6617, 0.242, 2.5, 0.494)
    assert v["Zref"] == -0.043  # "Zref =-0.43000E-01": the G12.5 field touches the "="
    assert (v["Alpha"], v["Beta"], v["Mach"]) == (2.67998, 0.0, 0.0)
    assert (v["CLtot"], v["CDtot"], v["e"]) == (0.66632, 0.01884, 0.7325)
    assert v["Xnp"] == 0.572626
    assert v["Clb Cnr / Clr Cnb"] == 0.154241
    assert v["Cnb"] == 0.116505  # not clobbered by the "... Clr Cnb  =   0.154241" spiral line
    assert s["controls"] == ["aileron", "elevator", "rudder"]
    assert s["suffix"] == "d1"
    assert s["control_derivatives"]["elevator"]["Cm"] == -0.021385
    assert s["control_derivatives"]["rudder"]["Cn"] == -0.001972
    assert s["deflections_deg"] == {"aileron": 0.00001, "elevator": -14.25802, "rudder": 0.0}
    assert s["lines"]["Cmq"] == line_of(text("vtol.st"), "Cmq =")


def test_keys_are_case_sensitive():
    body = text("uav-d01.st").replace("Cla =   0.000000", "Cla =   0.012345")
    v = parse_st(body)["values"]
    assert v["CLa"] == 5.412345  # lift-curve slope
    assert v["Cla"] == 0.012345  # rolling moment due to alpha: a different quantity
    assert v["Cma"] == -1.234 and v["CLq"] == 8.1 and v["Clq"] == 0.0
    assert v["CDtot"] == 0.032 and v["CDvis"] == 0.018


def test_d01_suffixes_and_four_controls():
    s = st("uav-d01.st")
    assert s["suffix"] == "d01"
    assert s["controls"] == ["elevator", "aileron", "rudder", "flap"]
    assert s["values"]["CLd01"] == 0.0123 and s["values"]["CDffd04"] == 0.00045
    assert s["control_derivatives"]["flap"] == {
        "CL": 0.016,
        "CY": 0.0,
        "Cl": 0.0,
        "Cm": -0.004,
        "Cn": 0.0,
        "CDff": 0.00045,
        "e": 0.0012,
    }
    assert s["values"]["Zref"] == -0.05  # "Zref =-0.50000E-01"


def test_negative_number_touching_equals():
    body = text("uav-d01.st").replace("Cma =  -1.234000", "Cma =-1.234000").replace("CLd01 =   0.0", "CLd01 =0.0")
    assert "Cma =-1.234000" in body
    v = parse_st(body)["values"]
    assert v["Cma"] == -1.234 and v["Cmb"] == 0.0 and v["CLd01"] == 0.0123


def test_d1_file_without_spiral_line_and_xnp():
    s = st("glider-d1.st")
    assert "Xnp" not in s["values"] and "Clb Cnr / Clr Cnb" not in s["values"]
    assert s["suffix"] == "d1" and s["controls"] == ["elevator", "rudder"]
    assert s["values"]["Cnb"] == 0.06 and s["values"]["Sref"] == 200.0
    out = to_yaml(s, parse_mass(text("glider.mass")), name="glider", source="test", speed=6.4)
    assert "spiral" not in out and "Xnp" not in out


@pytest.mark.parametrize(
    ("edit", "needle", "message"),
    [
        (lambda t: t.replace("Cmq = -13.289383", "Cmq = ***********"), "Cmq =", "not a finite number"),
        (lambda t: t.replace("CLa =   4.710093", "CLa =   4.71.0093"), "CLa =", "not a finite number"),
        (
            lambda t: t.replace(" y  mom.  Cm |    Cma =  -1.530320    Cmb =   0.000000\n", ""),
            "Stability-axis derivatives",
            "Cma not found",
        ),
        (
            lambda t: t.replace("  Sref = 0.66170       Cref = 0.24200       Bref =  2.5000    \n", ""),
            "Vortex Lattice Output",
            "Sref not found",
        ),
        (
            lambda t: t.replace(" Standard axis orientation,  X fwd, Z down", ""),
            "Vortex Lattice Output",
            "orientation",
        ),
        (lambda t: t + t, "Vortex Lattice Output -- Total Forces", "second AVL output"),
        (lambda t: t.replace("CLd2 =   0.006288", "CLd7 =   0.006288"), "CLd7", "no column heading"),
    ],
)
def test_broken_st_file_gives_the_line(edit, needle, message):
    body = edit(text("vtol.st"))
    with pytest.raises(AvlError) as err:
        parse_st(body, "broken.st")
    expected = line_of(body, needle)
    if "second" in message:  # the duplicate starts at the second occurrence
        expected = [i + 1 for i, line in enumerate(body.splitlines()) if needle in line][1]
    assert err.value.line == expected, err.value
    assert message in err.value.message
    assert str(err.value).startswith(f"broken.st:{expected}: ")


def test_not_an_st_output():
    with pytest.raises(AvlError) as err:
        parse_st("name: not AVL\nCLa = 5\n")
    assert err.value.line == 1 and "not an AVL ST" in err.value.message
    body = text("vtol.st").replace("Stability-axis derivatives...", "Geometry-axis derivatives...")
    with pytest.raises(AvlError) as err:
        parse_st(body)
    assert "body-axis" in err.value.message and err.value.line == line_of(body, "Geometry-axis")
    with pytest.raises(AvlError) as err:
        parse_st("")
    assert err.value.line == 1


# --- parse_mass ---------------------------------------------------------------------------------------------
def test_mass_scaling_and_shift_rules_against_hand_computation():
    m = parse_mass(text("glider.mass"))
    # The rows as AVL uses them, by hand from glider.mass (inches, grams):
    #   wings: '* 1.2 1 1 1 1.2 1.2 1.2 1 2 1' and '+ 0 0.2 ...': mass 50*1.2 = 60, x 3.0 + 0.2 = 3.2,
    #          Ixx 3000*1.2 = 3600, Iyy 150*1.2 = 180, Izz 3100*1.2 = 3720
    #   then '* 1 1 1 1 1 1 1' (7 numbers: FAC 1..7 = 1, Ixy Ixz Iyz keep 1, 2, 1) and '+ 0 0' (ADD 1..2 = 0):
    #   pod Ixz 5*2 = 10; the battery row has 4 numbers, its inertias are 0.
    rows = [  # mass, x, y, z, Ixx, Iyy, Izz, Ixz
        (60.0, 3.2, 10.0, 1.0, 3600.0, 180.0, 3720.0, 0.0),
        (60.0, 3.2, -10.0, 1.0, 3600.0, 180.0, 3720.0, 0.0),
        (20.0, -6.0, 0.0, 0.0, 0.0, 90.0, 90.0, 10.0),
        (15.0, 14.0, 0.0, 0.5, 0.0, 600.0, 600.0, 0.0),
        (30.0, -8.0, 0.0, -0.2, 0.0, 0.0, 0.0, 0.0),
        (8.0, 30.0, 0.0, 1.0, 60.0, 3.0, 62.0, 0.0),
        (6.0, 33.0, 0.0, 3.0, 30.0, 35.0, 5.0, 0.0),
    ]
    M = sum(r[0] for r in rows)
    xc, yc, zc = (sum(r[0] * r[k] for r in rows) / M for k in (1, 2, 3))
    # parallel-axis theorem, about the c.g. directly (amass.f sums about the origin and subtracts M cg^2)
    Ixx = sum(r[4] + r[0] * ((r[2] - yc) ** 2 + (r[3] - zc) ** 2) for r in rows)
    Iyy = sum(r[5] + r[0] * ((r[1] - xc) ** 2 + (r[3] - zc) ** 2) for r in rows)
    Izz = sum(r[6] + r[0] * ((r[1] - xc) ** 2 + (r[2] - yc) ** 2) for r in rows)
    Ixz = sum(r[7] + r[0] * (r[1] - xc) * (r[3] - zc) for r in rows)
    assert M == 199.0 and m["items"] == 7
    L, G = 0.0254, 0.001  # Lunit = 0.0254 m, Munit = 0.001 kg
    assert m["mass"] == pytest.approx(M * G, rel=1e-12)
    assert m["cg_lunit"] == pytest.approx((xc, yc, zc), rel=1e-12)
    assert m["cg"] == pytest.approx((xc * L, yc * L, zc * L), rel=1e-12)
    i = m["inertia"]
    for got, want in ((i["Ixx"], Ixx), (i["Iyy"], Iyy), (i["Izz"], Izz), (i["Ixz"], Ixz)):
        assert got == pytest.approx(want * G * L**2, rel=1e-12)
    assert i["Ixy"] == 0.0 and i["Iyz"] == 0.0
    assert m["g"] == 9.81 and m["rho"] == 1.225  # in the named units m, kg, s: not scaled by Lunit/Munit
    assert m["units"]["Lunit"] == {"value": 0.0254, "name": "m", "si": 0.0254, "name_si": 1.0}


def test_parallel_axis_totals_and_body_axes():
    body = "\n".join(
        [
            "Lunit = 1.0 m",
            "Munit = 1.0 kg",
            "Tunit = 1.0 s",
            " 1.0  1.0  0.5  1.0",
            " 1.0 -1.0  0.5 -1.0  0.1 0.2 0.3 0.04 0.05 0.06",
        ]
    )
    m = parse_mass(body)
    assert m["mass"] == 2.0 and m["cg"] == (0.0, 0.5, 0.0)
    i = m["inertia"]  # about the c.g. (0, 0.5, 0): arms (+1, 0, +1) and (-1, 0, -1)
    assert i["Ixx"] == pytest.approx(0.1 + 2.0)  # sum m (y^2 + z^2)
    assert i["Iyy"] == pytest.approx(0.2 + 4.0)  # sum m (x^2 + z^2)
    assert i["Izz"] == pytest.approx(0.3 + 2.0)  # sum m (x^2 + y^2)
    assert i["Ixz"] == pytest.approx(0.05 + 2.0)  # sum m x z: an integral of x z dm, as amass.f
    assert (i["Ixy"], i["Iyz"]) == pytest.approx((0.04, 0.06))
    b = m["inertia_body"]  # x_b = -x, z_b = -z: Ixz keeps its sign, Ixy and Iyz change
    assert b["Ixz"] == i["Ixz"] and b["Ixy"] == -i["Ixy"] and b["Iyz"] == -i["Iyz"]
    assert (b["Ixx"], b["Iyy"], b["Izz"]) == (i["Ixx"], i["Iyy"], i["Izz"])
    assert m["notes"] == ["no g line (AVL's default is 1.0): gravity is left to stabcli's standard 9.80665 m/s^2"]


def test_supergee_sample_matches_avl_doc_run_listing():
    """avl_doc.txt, "Run Case File Contents", lists what AVL computed from the SuperGee .mass sample:
    mass 0.231 kg, X_cg 2.95775, Z_cg 0.609524 Lunit, Ixx 0.165803E-01, Iyy 0.113692E-01,
    Izz 0.278108E-01, Izx -0.362168E-03 kg-m^2 (Izx is AVL's tensor element, -Ixz).
    The listing prints 6 figures; each value is asserted to half a unit in its last printed figure (measured
    within: x_cg 1.1e-6, z_cg 1.9e-7, Ixx, Iyy, Izz 3.0e-8 to 3.5e-8, Izx 3.7e-10 away). The rows' masses are
    whole grams (Munit 1 g), so the total is 0.231 kg but for round-off: measured equal, rel 1e-12."""
    m = parse_mass(text("supergee.mass"))
    assert m["mass"] == pytest.approx(0.231, rel=1e-12)
    assert m["cg_lunit"][0] == pytest.approx(2.95775, abs=5e-6)
    assert m["cg_lunit"][2] == pytest.approx(0.609524, abs=5e-7)
    i = m["inertia"]
    assert i["Ixx"] == pytest.approx(0.165803e-01, abs=5e-8)
    assert i["Iyy"] == pytest.approx(0.113692e-01, abs=5e-8)
    assert i["Izz"] == pytest.approx(0.278108e-01, abs=5e-8)
    assert -i["Ixz"] == pytest.approx(-0.362168e-03, abs=5e-10)
    assert m["inertia_body"]["Ixz"] == pytest.approx(+0.362168e-03, abs=5e-10)


def test_vtol_mass_matches_its_run_file():
    """vtol.run (same repository) lists mass 12.14 kg, Ixx 0.7316, Iyy 1.0664, Izz 1.6917, Izx -0.1279 kg-m^2
    for the one-row vtol.mass whose Ixz column is +0.1279: AVL stores -Ixz, stabcli's body-axis Ixz is +0.1279."""
    m = parse_mass(text("vtol.mass"))
    assert m["mass"] == 12.14 and m["cg"] == pytest.approx((0.494, 0.0, -0.043), rel=1e-12)
    b = m["inertia_body"]
    assert (b["Ixx"], b["Iyy"], b["Izz"]) == pytest.approx((0.7316, 1.0664, 1.6917), rel=1e-12)
    assert b["Ixz"] == pytest.approx(0.1279, rel=1e-12)


@pytest.mark.parametrize(
    ("line", "message"),
    [
        (" * 1.2 1 1 1", "column 1"),
        ("  10.0  1.0  0.0  0.0  # battery", "not a number"),
        ("  10.0  1.0  0.0", "found 3 numbers"),
        ("  10.0  1.0  0.0  0.0  1 1 1  0.5", "8 columns"),
        ("Xunit = 3 m", "unknown setting"),
        ("Lunit = 1 furlong", "unit name 'furlong'"),
    ],
)
def test_broken_mass_file_gives_the_line(line, message):
    body = text("vtol.mass").replace("Tunit = 1.0 s", "Tunit = 1.0 s\n" + line)
    with pytest.raises(AvlError) as err:
        parse_mass(body)
    assert err.value.line == line_of(body, line.strip()) and message in err.value.message


def test_mass_file_without_lunit_is_refused():
    body = text("vtol.mass").replace("Lunit = 1.0 m", "")
    with pytest.raises(AvlError, match="no Lunit line"):
        parse_mass(body)


# --- to_yaml ------------------------------------------------------------------------------------------------
def test_per_degree_control_derivative_to_per_radian(tmp_path):
    s = st("uav-d01.st")
    out = to_yaml(s, None, name="UAV", source="uav-d01.st", density=1.2, speed=25.0)
    assert "CL_de: 0.704738088 " in out  # 0.0123 /deg x 180/pi
    with pytest.raises(InputError) as err:  # no .mass file: only the missing mass section stops it
        load(tmp_path, out)
    assert [p.field for p in err.value.problems] == ["mass"]
    ac = load(tmp_path, with_mass(out))
    c = ac.controls.derivatives
    per_deg = {"CL_de": 0.0123, "Cm_de": -0.0415, "CD_de": 0.00021, "Cl_da": 0.0052, "CY_dr": 0.0029,
               "Cn_dr": -0.00115}  # the ST file's /deg values (CD_de: the Trefftz-plane CDffd01)  # fmt: skip
    assert {k: c[k] for k in per_deg} == pytest.approx(
        {k: v * 180 / math.pi for k, v in per_deg.items()}, rel=1e-9
    )
    # the reference sizes as printed, with the unit recorded as unknown
    assert (ac.reference.area, ac.reference.span, ac.reference.chord) == (1.2, 4.0, 0.3)
    assert "Lunit) is unknown" in flat(out) and "taken as m^2" in out
    # the control with no stabcli role is recorded, not dropped silently
    assert "AVL control 'flap' is not an elevator, aileron or rudder" in flat(out)
    assert "CLd = 0.9167324722" in flat(out)  # 0.016 /deg in /rad


def test_end_to_end_glider_with_mass_file(tmp_path):
    s, m = st("glider-d1.st"), parse_mass(text("glider.mass"))
    out = to_yaml(s, m, name="Test glider", source="glider-d1.st + glider.mass", density=None, speed=6.416)
    ac = load(tmp_path, out)
    L = 0.0254
    assert ac.reference.area == pytest.approx(200.0 * L**2, rel=1e-9)
    assert ac.reference.span == pytest.approx(40.0 * L, rel=1e-9)
    assert ac.reference.chord == pytest.approx(5.0 * L, rel=1e-9)
    assert ac.mass == pytest.approx(0.199, rel=1e-9) and ac.gravity == 9.81
    assert ac.inertia.axes == "body"
    assert ac.inertia.Ixz == pytest.approx(m["inertia"]["Ixz"], rel=1e-9)
    assert ac.flight.density == 1.225 and ac.flight.speed == 6.416
    assert ac.flight.alpha0 == pytest.approx(math.radians(4.2))
    a = ac.aero.values
    assert (a["CL"], a["CD"], a["CL_alpha"], a["Cm_alpha"], a["Cm_q"]) == (0.6, 0.0285, 5.2, -0.9, -12.0)
    assert (a["Cl_beta"], a["Cn_beta"], a["Cl_p"], a["Cn_r"]) == (-0.08, 0.06, -0.52, -0.05)
    assert "CD_alpha" not in a and "Cm_alphadot" not in a
    assert ac.aero.longitudinal and ac.aero.lateral
    names = {mode.name for mode in stabcli.modes(ac).modes}
    assert names == {"short_period", "phugoid", "roll", "dutch_roll", "spiral"}
    # the conversions are recorded at the top of the file
    head = out.split("\nname:")[0]
    assert all(line.startswith("#") for line in head.splitlines())
    for phrase in (
        "Lunit = 0.0254 m",
        "per radian (x 180/pi",
        "Ixz is unchanged",
        "CL_alphadot, Cm_alphadot",
        "Mach 0",
        "Standard axis orientation",
    ):
        assert phrase in flat(head), phrase


def test_vtol_modes_agree_with_avls_own_linear_model(tmp_path):
    """AVL's MODE system matrix of the same run (bernhardpg/vtol-system-identification,
    avl_model/avl_outputs/state_space_matrix; states u w q theta / v p r phi, body axes, V = 21 m/s).

    AVL adds the apparent mass and inertia of the air to the rigid body (amode.f, SYSMAT: "mass and inertia
    tensors (real + apparent)"), which stabcli does not, so the roots agree to a few per cent, not exactly. The
    Ixz sign matters here: with Ixz negated the Dutch roll damping is -1.19 1/s, 13 % from AVL's -1.06."""
    A_long = [
        [-0.0056, 0.4887, -0.9705, -9.8100],
        [-0.7699, -3.2958, 20.0172, 0.0],
        [0.1293, -2.7615, -2.9048, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ]
    A_lat = [
        [-0.2484, 1.1028, -20.7073, 9.8100],
        [-0.7526, -16.6670, 4.8338, 0.0],
        [1.3694, -2.6875, -1.1071, 0.0],
        [0.0, 1.0, 0.0, 0.0],
    ]
    avl = sorted(np.linalg.eigvals(A_long), key=abs) + sorted(np.linalg.eigvals(A_lat), key=abs)
    phugoid, sp = avl[0], avl[3] if avl[3].imag > 0 else avl[2]
    spiral, dutch, roll = avl[4], next(x for x in avl[4:] if x.imag > 0), avl[7]
    out = to_yaml(st("vtol.st"), parse_mass(text("vtol.mass")), name="VTOL", source="vtol.st", speed=21.0)
    got = {m.name: m.eigenvalue for m in stabcli.modes(load(tmp_path, out)).modes}
    # Tolerances: the differences measured when this test was written (short period 4.2 %, phugoid 0.2 %, roll
    # 6.2 %, Dutch roll 0.8 % in omega_n and 2.7 % in damping, spiral 0.021 1/s) with about a third more room.
    # They are AVL's apparent mass, not an accuracy claim; they catch a sign or unit slip, which moves a root far
    # more (the Ixz sign alone: 13 %).
    assert abs(got["short_period"]) == pytest.approx(abs(sp), rel=0.06)
    assert got["phugoid"].imag == pytest.approx(abs(phugoid.imag), rel=0.02)
    assert got["roll"].real == pytest.approx(roll.real, rel=0.08)
    assert abs(got["dutch_roll"]) == pytest.approx(abs(dutch), rel=0.02)
    assert got["dutch_roll"].real == pytest.approx(dutch.real, rel=0.05)
    assert spiral.real > 0 and got["spiral"].real > 0 and abs(got["spiral"].real - spiral.real) < 0.03


def _geometric(body: str) -> str:
    """The same run printed in AVL's 'Geometric axis orientation' (DERMATS/OUTTOT multiply these by DIR = +1
    instead of -1): every DIR-signed value negated."""
    keys = [
        "Cla",
        "Clb",
        "Cna",
        "Cnb",
        "CLp",
        "CLr",
        "CYp",
        "CYr",
        "Cmp",
        "Cmr",
        "Clq",
        "Cnq",
        "CXtot",
        "CZtot",
        "Cltot",
        "Cntot",
        "Cl'tot",
        "Cn'tot",
        "pb/2V",
        "rb/2V",
        "p'b/2V",
        "r'b/2V",
    ]
    keys += [f"C{q}d{k:02d}" for q in "ln" for k in range(1, 5)]
    body = body.replace("Standard axis orientation,  X fwd, Z down", "Geometric axis orientation,  X aft, Z up  ")
    body = body.replace("Clb Cnr / Clr Cnb", "SPIRAL")  # keep the ratio's "Cnb =" out of the edit
    for key in keys:
        pattern = rf"(?<![\w']){re.escape(key)}(\s*=\s*)([-+]?\d+\.\d+)"
        body = re.sub(pattern, lambda m: f"{m.group(0)[: m.start(2) - m.start(0)]}{-float(m.group(2)):.6f}", body)
    return body.replace("SPIRAL", "Clb Cnr / Clr Cnb")


def test_geometric_orientation_is_turned_to_stabcli_signs(tmp_path):
    body = text("uav-d01.st").replace("Cla =   0.000000", "Cla =   0.004000")
    standard, geometric = parse_st(body), parse_st(_geometric(body))
    assert geometric["axes"] == "geometric"
    assert geometric["values"]["Clb"] == 0.065 and geometric["values"]["Clp"] == -0.56  # Clp is not DIR-signed
    kw = {"name": "UAV", "source": "test", "density": 1.2, "speed": 25.0}
    a = load(tmp_path, with_mass(to_yaml(standard, None, **kw)), "a.yaml")
    out = to_yaml(geometric, None, **kw)
    assert "Geometric axis orientation" in flat(out) and "negated" in flat(out)
    b = load(tmp_path, with_mass(out), "b.yaml")
    assert a.aero.values == b.aero.values
    assert a.controls.derivatives == b.controls.derivatives
    assert b.aero.values["Cl_beta"] == -0.065 and b.aero.values["Cn_beta"] == 0.071
    assert "Cla = 0.004" in flat(out)  # a dropped coupling, in stabcli's sign


def test_missing_density_or_speed():
    s = st("glider-d1.st")
    with pytest.raises(AvlError, match="air density is needed") as err:
        to_yaml(s, None, name="g", source="s", density=None, speed=6.0)
    assert err.value.line is None
    # V = sqrt(2 m g/(rho S CL)): glider.mass 1.2 x (50 + 50) + 20 + 15 + 30 + 8 + 6 = 199 g, g 9.81, rho 1.225;
    # the ST file's Sref = 200 in^2 = 0.129032 m^2, CLtot = 0.6: 6.4163 m/s
    with pytest.raises(AvlError, match=r"airspeed is needed.*level flight .* would be 6\.416 m/s"):
        to_yaml(s, parse_mass(text("glider.mass")), name="g", source="s", density=None, speed=None)
    with pytest.raises(AvlError, match="airspeed is needed"):
        to_yaml(s, None, name="g", source="s", density=1.2, speed=None)


def test_density_argument_overrides_mass_file(tmp_path):
    out = to_yaml(st("vtol.st"), parse_mass(text("vtol.mass")), name="V", source="s", density=1.0, speed=21.0)
    ac = load(tmp_path, out)
    assert ac.flight.density == 1.0
    assert "overrides the .mass file's rho" in flat(out)
    assert "is not level flight at this speed" in flat(out)  # W/(qS) no longer matches AVL's CLtot
