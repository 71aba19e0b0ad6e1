"""The trimmed state every command linearises about (issue 15): a c.g. move re-trimmed by the elevator, a lattice
airplane flown by its own lattice at each condition, the inertias turned into the trimmed stability axes.

Expected values are independent: the 747's longitudinal matrix written out here from rigid-body kinematics and
the elevator's V^2 moment (tests/matrices.py ``lon_cg``), the numbers of the review that filed the issue (its own
re-trimmed hand model, 3 figures), the same aircraft file written with the swept value and analysed afresh, AVL
itself re-run at the swept speed (OptVL, the dev extra), and the inertia tensor turned with numpy.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from matrices import lon_cg

from stabcli import airplane, load_aircraft, sources
from stabcli.analysis import linear_systems
from stabcli.core import condition
from stabcli.core.derivatives import from_coefficients

ROOT = Path(__file__).resolve().parents[2]
TRAINER = ROOT / "tests" / "data" / "trainer-lattice.yaml"


def roots(ac, values=None) -> dict:
    """{motion: sorted eigenvalues} of the airplane at ``values`` (airplane.point)."""
    p = airplane.point(ac, values or {})
    return {s.motion: np.sort_complex(np.linalg.eigvals(s.A)) for s in linear_systems(ac, p)}


@pytest.mark.parametrize(("a", "phugoid"), [(1.0, 0.0753), (-0.8, 0.0648)])
def test_a_cg_move_of_the_747_is_retrimmed(b747, a, phugoid):
    """The 747 (aircraft/747.yaml) with its c.g. 1 m aft and 0.8 m forward: the longitudinal roots are those of the
    kinematic transfer with the elevator's V^2 moment (``lon_cg(trimmed=True)``, written out in the tests) to
    1e-9, and the phugoid frequency the review's re-trimmed 0.0753 and 0.0648 rad/s (its 3 figures: 2e-3) where
    the untrimmed transfer gave 0.0973 and 0.0565."""
    ac = load_aircraft(str(ROOT / "aircraft/747.yaml"))
    got = roots(ac, {"cg": ac.geometry.x_cg + a})["longitudinal"]
    want = np.sort_complex(np.linalg.eigvals(lon_cg(b747, a, trimmed=True)))
    assert np.allclose(got, want, rtol=1e-9, atol=0)
    slow = min(got, key=abs)
    assert abs(slow) == pytest.approx(phugoid, rel=2e-3)
    untrimmed = min(np.linalg.eigvals(lon_cg(b747, a)), key=abs)
    assert abs(abs(untrimmed) / phugoid - 1) > 0.1  # the model without the trim is far off


@pytest.mark.parametrize("seed", range(5))
def test_the_retrimmed_transfer_is_cm_u_plus_a_over_c_cl_u(seed):
    """The issue's closed form in stability axes (c.g. a aft along the velocity): Cm_u' = Cm_u + (a/c) CL_u, and
    Cm_alpha' = Cm_alpha + (a/c)(CL_alpha + CD) (the normal-force slope), on random coefficients."""
    rng = np.random.default_rng(seed)
    k = {key: float(rng.normal()) for key in ("CL_u", "Cm_u", "CL_alpha", "Cm_alpha", "CD", "CD_alpha", "CL_q")}
    k["CL"] = 0.5
    a, c, rho, V, S, m, g = 0.7, 3.0, 0.9, 80.0, 30.0, None, 9.81
    m = k["CL"] * 0.5 * rho * V**2 * S / g  # the lift holds the weight
    ref = dict(rho=rho, V=V, S=S, b=10.0, cbar=c, m=m, g=g, gamma0=0.0)
    d = condition.trimmed_transfer(from_coefficients(k, **ref), -a, 0.0, m * g, 0.0, V)
    moved = from_coefficients({**k, "Cm_u": k["Cm_u"] + a / c * k["CL_u"],
                               "Cm_alpha": k["Cm_alpha"] + a / c * (k["CL_alpha"] + k["CD"])}, **ref)  # fmt: skip
    assert d["M_u"] == pytest.approx(moved["M_u"], rel=1e-12, abs=1e-9)
    assert d["M_w"] == pytest.approx(moved["M_w"], rel=1e-12, abs=1e-9)


def test_a_speed_sweep_trims_the_elevator_with_the_lift(tmp_path):
    """A coefficient file with CL_de and Cm_de flown 20 % faster: alpha and the elevator from the 2 x 2 system
    CL_alpha da + CL_de de = dCL, Cm_alpha da + Cm_de de = 0, solved here with numpy (Etkin & Reid Sec. 2.4)."""
    ac = load_aircraft(str(ROOT / "tests/data/citation-ce500.yaml"))
    c = airplane.airframe(ac).coefficients
    e = ac.controls.derivatives
    V = 1.2 * ac.flight.speed
    p = airplane.point(ac, {"speed": V})
    CL = ac.mass * ac.gravity * math.cos(ac.flight.gamma0) / (0.5 * ac.flight.density * V**2 * ac.reference.area)
    da, de = np.linalg.solve([[c["CL_alpha"], e.get("CL_de", 0.0)], [c["Cm_alpha"], e["Cm_de"]]],
                             [CL - c["CL"], 0.0])  # fmt: skip
    assert p.trim["elevator_change"] == pytest.approx(de, rel=1e-12)
    assert p.trim["alpha_body"] == pytest.approx(ac.flight.alpha0 + da, rel=1e-12)


def written(tmp_path: Path, name: str, change) -> Path:
    """The trainer's lattice file with ``change(doc)`` applied, written anew."""
    doc = yaml.safe_load(TRAINER.read_text(encoding="utf-8"))
    change(doc)
    out = tmp_path / name
    out.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return out


def flown(tmp_path, speed=None, mass=None, cg=0.0, density=None) -> tuple[dict, dict]:
    """(roots of the sweep point, roots of the file written with those values)."""
    ac = sources.resolve(load_aircraft(str(TRAINER)))
    values = {k: v for k, v in (("speed", speed), ("mass", mass), ("density", density)) if v is not None}
    if cg:
        values["cg"] = cg

    def change(doc):
        for key, value in (("speed", speed), ("density", density)):
            if value is not None:
                doc["flight"][key] = value
        if mass is not None:
            doc["mass"]["mass"] = mass
        doc["lattice"]["reference_point"][0] += cg

    other = sources.resolve(load_aircraft(str(written(tmp_path, "flown.yaml", change))))
    return roots(ac, values), roots(other)


@pytest.mark.parametrize("factor", [0.8, 1.25])
def test_a_lattice_airplane_swept_in_speed_is_the_file_flown_at_that_speed(tmp_path, factor):
    """Issue 15: the sweep point of a lattice airplane is the same file with only its speed changed, trimmed
    and linearised afresh by the lattice (the review found the spiral 58 % off and called divergent): every root to
    1e-9 (the same lattice solved the same way; the sweep interpolates nothing at two points)."""
    a, b = flown(tmp_path, speed=11.0 * factor)
    for motion in a:
        assert np.allclose(a[motion], b[motion], rtol=1e-9, atol=1e-12), motion


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(speed=st.floats(8.0, 16.0), mass=st.floats(1.0, 1.5), cg=st.floats(-0.02, 0.02),
       density=st.floats(0.9, 1.225))  # fmt: skip
def test_any_sweep_point_of_a_lattice_airplane_is_the_file_with_that_value(tmp_path, speed, mass, cg, density):
    """Property (issue 15): for any speed, mass, c.g. and density, the sweep point equals `modes` of the file with
    those values written into it, within 1e-6 (the c.g. moved by the solver's exact change of reference point,
    the file by a new factorisation)."""
    a, b = flown(tmp_path, speed=speed, mass=mass, cg=cg, density=density)
    for motion in a:
        assert np.allclose(a[motion], b[motion], rtol=1e-6, atol=1e-9), motion


def test_a_speed_sweep_interpolated_in_mach_keeps_the_lattice_exact():
    """Many Mach numbers at once are interpolated between Chebyshev nodes (core.vlm.solver.at_mach): at 40
    points from 8 to 16 m/s every point's derivatives equal a fresh solution's within 1e-9 (rel) or 1e-10."""
    from stabcli import equilibrium
    from stabcli.core import vlm

    ac = sources.resolve(load_aircraft(str(TRAINER)))
    V = np.linspace(8.0, 16.0, 40)
    mach = equilibrium.mach_number(ac, V, ac.flight.density, None)
    states = equilibrium.lattice_states(ac, V, ac.flight.density, ac.mass, 0.0, mach)
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    lat = vlm.build_lattice(surfaces)
    for i in (0, 17, 39):
        CL = ac.mass * ac.gravity / (0.5 * ac.flight.density * V[i] ** 2 * ref.S)
        one = vlm.scalar(vlm.analyse(lat, ref, mach=float(mach[i]), CL=CL, cd0=cd0, options=options))
        for k, v in states.coefficients.items():
            assert v[i] == pytest.approx(one.coefficients[k], rel=1e-9, abs=1e-10), k
        assert states.alpha[i] == pytest.approx(one.alpha, rel=1e-10)


def test_a_lattice_airplane_turns_its_inertias_by_the_trimmed_alpha():
    """The trainer's lattice trims at alpha 0.92 deg; its body-axis inertias are turned into those stability
    axes (here with numpy: J_s = C J C^T, C the nose-down turn by alpha), not held at alpha = 0."""
    ac = sources.resolve(load_aircraft(str(TRAINER)))
    alpha = ac.estimate.alpha
    assert ac.flight.alpha0 == alpha and alpha > math.radians(0.5)
    i = ac.inertia
    J = np.array([[i.Ixx, 0, -i.Ixz], [0, i.Iyy, 0], [-i.Ixz, 0, i.Izz]])
    c, s = math.cos(alpha), math.sin(alpha)
    C = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    Js = C @ J @ C.T
    Ixx, Iyy, Izz, Ixz = airplane.point(ac, apparent=False).inertia
    assert (Ixx, Iyy, Izz, Ixz) == pytest.approx((Js[0, 0], Js[1, 1], Js[2, 2], -Js[0, 2]), rel=1e-12)


@pytest.mark.parametrize("speed", [8.0, 15.0])
def test_a_lattice_speed_sweep_matches_avl_rerun_at_each_speed(avl, speed):
    """AVL (OptVL) re-run on the trainer's surfaces at the sweep point's CL and Mach: the sweep point's trimmed
    alpha and elevator within 1e-7 rad and every derivative within 1e-6 (the lattice equals AVL to 1e-8 on one
    condition; here the condition is a new right-hand side of the same factorisation)."""
    from stabcli import equilibrium

    ac = sources.resolve(load_aircraft(str(TRAINER)))
    rho = ac.flight.density
    mach = equilibrium.mach_number(ac, speed, rho, None)
    st_ = equilibrium.lattice_states(ac, speed, rho, ac.mass, 0.0, mach)
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    CL = ac.mass * ac.gravity / (0.5 * rho * speed**2 * ref.S)
    theirs, _ = avl.avl_analysis(surfaces, ref, mach=float(mach), CL=CL, cd0=cd0, options=options)
    assert st_.alpha[0] == pytest.approx(theirs.alpha, abs=1e-7)
    assert st_.pitch_control[1][0] == pytest.approx(theirs.deflections["elevator"], abs=1e-7)
    for k, v in st_.coefficients.items():
        if k in theirs.coefficients:
            assert v[0] == pytest.approx(theirs.coefficients[k], rel=1e-6, abs=1e-7), k


@pytest.mark.parametrize("cg", [None, 0.16])
def test_static_of_a_lattice_file_gives_avls_neutral_point(avl, cg):
    """`static` of the trainer's lattice file (its own c.g., and --cg 0.16 m): AVL's neutral point Xnp (OptVL, at
    the file's condition and that c.g.) within 0.2 % of the chord, the issue's tolerance (the derivatives' margin
    uses the normal-force slope CL_alpha + CD where AVL's uses CL_alpha: measured 0.05 % of c apart)."""
    from stabcli import equilibrium
    from stabcli.analysis import static_stability

    ac = sources.resolve(load_aircraft(str(TRAINER)))
    r = static_stability(ac, cg)
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    if cg is not None:
        ref = ref._replace(point=(cg, *ref.point[1:]))
    rho, V = ac.flight.density, ac.flight.speed
    CL = ac.mass * ac.gravity / (0.5 * rho * V**2 * ref.S)
    mach = equilibrium.mach_number(ac, V, rho, None)
    theirs, _ = avl.avl_analysis(surfaces, ref, mach=float(mach), CL=CL, cd0=cd0, options=options)
    assert r.derivatives["neutral_point"] == pytest.approx(theirs.neutral_point, abs=0.002 * ref.c)
    assert r.derivatives["static_margin"] == pytest.approx((theirs.neutral_point - ref.point[0]) / ref.c,
                                                            abs=0.002)  # fmt: skip


def test_trim_of_an_imported_avl_file_gives_avls_elevator(avl, tmp_path):
    """`import avl` of AVL's trainer (.avl, .mass, .run), then `trim`: the elevator and alpha of AVL's own trim
    of that run case (CL 0.3971 from the weight, Cm = 0 by the elevator; OptVL) within 0.05 deg, the issue's
    tolerance; the import keeps the run case's Mach 0 (AVL's Prandtl-Glauert Mach, beside the speed), so the two
    agree to 1e-6 deg."""
    import json

    from conftest import run

    folder = ROOT / "aircraft" / "avl"
    out = tmp_path / "trainer.yaml"
    r = run("import", "avl", str(folder / "trainer.avl"), "--mass", str(folder / "trainer.mass"), "--run",
            str(folder / "trainer.run"), "-o", str(out))  # fmt: skip
    assert r.exit_code == 0, r.stderr
    doc = json.loads(run("trim", str(out), "-f", "json").stdout)
    ac = sources.resolve(load_aircraft(str(out)))
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    theirs, _ = avl.avl_analysis(surfaces, ref, mach=0.0, CL=doc["CL"], cd0=cd0, options=options)
    assert ac.flight.mach == 0.0 and ac.flight.mach_given
    assert math.degrees(doc["elevator"]) == pytest.approx(math.degrees(theirs.deflections["elevator"]), abs=1e-6)
    assert math.degrees(doc["alpha_body"]) == pytest.approx(math.degrees(theirs.alpha), abs=1e-6)
    W = ac.mass * ac.gravity
    assert doc["thrust"] == pytest.approx(doc["CD"] / doc["CL"] * W, rel=1e-12)  # level flight: T = D


def test_trim_of_a_lattice_file_at_a_cl_flies_the_speed_for_it():
    """`trim --cl 0.6` of a lattice file: the lattice trimmed at the speed sqrt(2 W / (rho S CL)) that flies it
    (the weight is the file's), so its CL is 0.6 to the trim's 1e-12; `--control incidence` is refused (exit 2)."""
    import json

    from conftest import run

    doc = json.loads(run("trim", str(TRAINER), "--cl", "0.6", "-f", "json").stdout)
    assert doc["CL"] == pytest.approx(0.6, rel=1e-12)
    assert doc["speed"] == pytest.approx(math.sqrt(2 * 1.2 * 9.81 / (1.225 * 0.4 * 0.6)), rel=1e-12)
    r = run("trim", str(TRAINER), "--control", "incidence")
    assert r.exit_code == 2 and r.stdout == "" and "pitch control" in r.stderr


def test_a_large_sweep_interpolates_the_trim_from_a_grid_of_trims():
    """Beyond ``GRID_MIN`` points the trim is interpolated on a Chebyshev grid in (CL, Mach, c.g.): for a
    3,000-point speed and c.g. sweep of the trainer, the derivatives, alpha and elevator at a few points equal the
    lattice trimmed there directly within 1e-9 (rel) or 1e-10."""
    from stabcli import equilibrium

    ac = sources.resolve(load_aircraft(str(TRAINER)))
    n = equilibrium.GRID_MIN + 1000
    V = np.linspace(8.0, 16.0, n)
    cg = np.linspace(-0.01, 0.01, n)[::-1]
    rho = ac.flight.density
    mach = equilibrium.mach_number(ac, V, rho, None)
    big = equilibrium.lattice_states(ac, V, rho, ac.mass, 0.0, mach, cg)
    pick = np.array([0, 1234, n - 1])
    few = equilibrium.lattice_states(ac, V[pick], rho, ac.mass, 0.0, mach[pick], cg[pick])
    for k, v in few.coefficients.items():
        assert big.coefficients[k][pick] == pytest.approx(v, rel=1e-9, abs=1e-10), k
    assert big.alpha[pick] == pytest.approx(few.alpha, rel=1e-10)
    assert big.pitch_control[1][pick] == pytest.approx(few.pitch_control[1], rel=1e-10)


def test_a_derivative_file_with_a_geometry_moves_its_derivatives_with_the_lattice():
    """The 747 (derivatives of Etkin & Reid, and a parametric geometry) flown 10 % slower: every coefficient
    derivative moves by the lattice's change from the file's condition (CL 0.654, Mach 0.80) to the point's (CL
    0.808, Mach 0.72), computed here with core.vlm directly on the parametric surfaces (1e-9); at the file's own
    speed the change is zero (to round-off) and the roots are those of `modes` (1e-10)."""
    from stabcli import equilibrium
    from stabcli.core import vlm

    ac = load_aircraft(str(ROOT / "aircraft/747.yaml"))
    f = ac.flight
    V = np.array([f.speed, 0.9 * f.speed])
    mach = equilibrium.mach_number(ac, V, f.density, f.altitude)
    inc = equilibrium.condition_increments(ac, V, f.density, ac.mass, 0.0, mach)
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    lat = vlm.build_lattice(surfaces)
    CL = ac.mass * ac.gravity / (0.5 * f.density * V**2 * ref.S)
    at = [vlm.scalar(vlm.analyse(lat, ref, mach=float(M), CL=float(c), cd0=cd0, options=options)).coefficients
          for M, c in zip(mach, CL, strict=True)]  # fmt: skip
    for k in ("CL_alpha", "Cm_alpha", "Cm_q", "Cl_beta", "Cn_beta", "Cl_p", "Cn_p", "Cl_r", "Cn_r"):
        assert abs(inc[k][0]) < 1e-12  # zero but for the round-off of a batched trim
        assert inc[k][1] == pytest.approx(at[1][k] - at[0][k], rel=1e-9, abs=1e-12), k
    assert abs(inc["Cl_r"][1]) > 1e-3  # the lift-dependent roll due to yaw rate moves with CL
    own = roots(ac, {"speed": f.speed})
    plain = roots(ac)
    for motion in own:
        assert np.allclose(own[motion], plain[motion], rtol=1e-10, atol=1e-14), motion


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(speed=st.floats(120.0, 240.0), weight=st.floats(2000.0, 3500.0), gamma=st.floats(-3.0, 3.0))
def test_a_derivative_file_swept_is_the_file_written_at_its_trim(tmp_path, speed, weight, gamma):
    """Property (issue 15) for a coefficient file (the Navion of NASA CR-96008): the sweep point at any speed,
    weight and flight-path angle equals `modes` of the file with those values and the point's trim written in
    (CL, CD, alpha_deg, and the inertias as body-axis values, since the file's stability axes turn with alpha),
    within 1e-6: the re-trim is the file's own linear model flown there, nothing else."""
    ft, lbf = 0.3048, 4.4482216152605
    path = ROOT / "aircraft/navion-coefficients.yaml"
    ac = load_aircraft(str(path))
    values = {"speed": speed * ft, "weight": weight * lbf, "gamma_deg": math.radians(gamma)}
    trim = airplane.point(ac, values).trim
    doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    alpha0 = math.radians(doc["flight"]["alpha_deg"])
    i = doc["mass"]["inertia"]
    J = np.array([[i["Ixx"], 0, -i["Ixz"]], [0, i["Iyy"], 0], [-i["Ixz"], 0, i["Izz"]]])
    c, s = math.cos(alpha0), math.sin(alpha0)
    C = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])  # body -> stability axes of the file's trim
    Jb = C.T @ J @ C
    doc["mass"]["inertia"] = {"axes": "body", "Ixx": float(Jb[0, 0]), "Iyy": float(Jb[1, 1]),
                              "Izz": float(Jb[2, 2]), "Ixz": float(-Jb[0, 2])}  # fmt: skip
    doc["mass"]["weight"] = weight
    doc["flight"].update(speed=speed, alpha_deg=math.degrees(float(trim["alpha_body"])), gamma_deg=gamma)
    doc["aero"]["coefficients"].update(CL=float(trim["CL"]), CD=float(trim["CD"]))
    del doc["expect"]
    out = tmp_path / "navion-there.yaml"
    out.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    a, b = roots(ac, values), roots(load_aircraft(str(out)))
    for motion in a:
        assert np.allclose(a[motion], b[motion], rtol=1e-6, atol=1e-9), motion


@pytest.mark.parametrize("speed", [8.0, 15.0])
def test_a_lattice_speed_sweep_point_has_avls_modes(avl, speed):
    """AVL's own MODE eigenvalues (OptVL: its level-flight trim at that speed and its apparent mass) against the
    sweep point's linear model, set up with AVL's reference attitude (elevation 0: theta0 = -alpha; see
    tests/reference/test_vlm_avl.py): every mode within the issue's 0.5 % (|ds|/|s|). Measured: 0.29 % at most
    (the spiral), the longitudinal modes to 1e-5; the Dutch roll 0.02 %, which was 0.51 % before the profile
    drag's side force in sideslip and the air's momentum entered the model as they do AVL's
    (``airplane.profile_drag_side_force``, ``airplane.added_apparent_mass``)."""
    import sys

    sys.path.insert(0, str(ROOT / "tests" / "reference"))
    from test_vlm_avl import named

    from stabcli import equilibrium
    from stabcli.core import linear

    ac = sources.resolve(load_aircraft(str(TRAINER)))
    p = airplane.point(ac, {"speed": speed})
    a = p.trim["alpha_body"]
    Ixx, Iyy, Izz, Ixz = p.inertia
    lon = np.linalg.eigvals(linear.longitudinal_matrix(p.derivatives, p.m, Iyy, speed, 0.0, -a, p.g))
    lat = np.linalg.eigvals(linear.lateral_matrix(p.derivatives, p.m, Ixx, Izz, Ixz, speed, 0.0, -a, p.g))
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    i = ac.inertia
    spec = dict(mass=ac.mass, Ixx=i.Ixx, Iyy=i.Iyy, Izz=i.Izz, Ixz=i.Ixz, speed=speed, density=ac.flight.density,
                gravity=ac.gravity)  # fmt: skip
    mach = float(equilibrium.mach_number(ac, speed, ac.flight.density, None))
    _, eig = avl.avl_analysis(surfaces, ref, mach=mach, cd0=cd0, options=options, mass=spec)
    for mode, s in named(lon, lat).items():
        theirs = eig[np.argmin(np.abs(eig - s))]
        assert abs(s - theirs) <= 0.005 * abs(theirs), (mode, s, theirs)


def test_speed_and_mach_together_fly_the_given_mach(tmp_path):
    """`flight: {speed, density, mach}`: the Mach number of the compressibility corrections as given (a
    non-standard day, AVL's run-case Mach), not the standard atmosphere's: the trainer's lattice at Mach 0.3 gives
    vlm.analyse's derivatives at Mach 0.3 (1e-12); a speed sweep scales that Mach with the speed (its speed of
    sound V/M is the file's), and a Mach sweep flies at M V/M0."""
    from stabcli.core import vlm

    path = written(tmp_path, "mach.yaml", lambda doc: doc["flight"].update(mach=0.3))
    ac = sources.resolve(load_aircraft(str(path)))
    assert ac.flight.mach == 0.3 and ac.flight.mach_given
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    CL = ac.mass * ac.gravity / (ac.flight.dynamic_pressure * ref.S)
    direct = vlm.scalar(vlm.analyse(vlm.build_lattice(surfaces), ref, mach=0.3, CL=CL, cd0=cd0, options=options))
    assert ac.estimate.coefficients["CL_alpha"] == pytest.approx(direct.coefficients["CL_alpha"], rel=1e-12)
    assert airplane.mach_at(ac, {"speed": 2 * ac.flight.speed}) == pytest.approx(0.6, rel=1e-12)
    assert airplane.flight_values(ac, {"mach": 0.15})[0] == pytest.approx(0.5 * ac.flight.speed, rel=1e-12)


def flapped(doc):
    """The trainer with its ailerons made a flap (both sides down together: SgnDup +1), set at 5 deg."""
    for surface in doc["lattice"]["surfaces"]:
        for section in surface["sections"]:
            for c in section.get("controls", []):
                if c["name"] == "aileron":
                    c.update(name="flap", sign_duplicate=1.0)
    doc["flight"]["controls_deg"] = {"flap": 5.0}


def test_a_control_held_fixed_in_the_trim_as_avl_holds_it(avl, tmp_path):
    """`flight: controls_deg: {flap: 5}`: the lattice trims alpha and the elevator with the flap at 5 deg, as AVL
    does with the flap set (OptVL: D1 D1 5): alpha and elevator within 1e-7 rad, every derivative within 1e-6;
    the flap lowers the trimmed alpha (here by 0.88 deg)."""
    ac = sources.resolve(load_aircraft(str(written(tmp_path, "flap.yaml", flapped))))
    plain = sources.resolve(load_aircraft(str(TRAINER)))
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    CL = ac.mass * ac.gravity / (ac.flight.dynamic_pressure * ref.S)
    mach = float(airplane.mach_at(ac, {}))
    theirs, _ = avl.avl_analysis(surfaces, ref, mach=mach, CL=CL, cd0=cd0, options=options,
                                 deflections={"flap": math.radians(5.0)})  # fmt: skip
    est = ac.estimate
    assert est.deflections["flap"] == pytest.approx(math.radians(5.0), rel=1e-12)
    assert est.alpha == pytest.approx(theirs.alpha, abs=1e-7)
    assert est.deflections["elevator"] == pytest.approx(theirs.deflections["elevator"], abs=1e-7)
    for k, v in est.coefficients.items():
        if k in theirs.coefficients and k != "CD":
            assert v == pytest.approx(theirs.coefficients[k], rel=1e-6, abs=1e-7), k
    assert plain.estimate.alpha - est.alpha > math.radians(0.5)
    # and a sweep point flies with the flap set too: the file at its own speed, swept
    p = airplane.point(ac, {"speed": ac.flight.speed})
    assert p.trim["alpha_body"] == pytest.approx(est.alpha, rel=1e-9)


def test_a_fixed_control_must_be_one_of_the_lattice_and_not_the_trim(tmp_path):
    from stabcli.errors import InputError

    for controls, phrase in (({"flpa": 5.0}, "no control 'flpa'"), ({"elevator": 2.0}, "trims the pitching")):
        path = written(tmp_path, "bad.yaml", lambda doc, c=controls: doc["flight"].update(controls_deg=c))
        with pytest.raises(InputError) as exc:
            load_aircraft(str(path))
        assert phrase in str(exc.value)
