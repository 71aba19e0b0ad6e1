"""AVL (Athena Vortex Lattice, M. Drela and H. Youngren, MIT) -> stabcli aircraft file.

Three steps, each usable on its own::

    from stabcli.importers.avl import parse_mass, parse_st, to_yaml
    st = parse_st(open("cruise.st").read(), source="cruise.st")      # AVL OPER command ST, written to a file
    mass = parse_mass(open("plane.mass").read())                      # AVL's optional .mass file
    text = to_yaml(st, mass, name="My plane", source="AVL 3.40, cruise.st", density=None, speed=21.0)

What was read, and from where (public copies of AVL's own documentation and source):

* ``avl_doc.txt``, the AVL User Primer (3.30, 18 Aug 2010; repository RobotLocomotion/avl, file avl_doc.txt):
  "Geometry Input File -- Coordinate system" (X downstream, Y out the right wing, Z up; lengths in "Lunit");
  "Mass Input File -- xxx.mass" (units, g and rho, ``*`` and ``+`` lines, rows of mass, x, y, z and inertias
  about the item's own c.g.); "OPER Routine -- Output" (stability axes tilted up by alpha from the body axes,
  the CL/CD/CY and Cl/Cm/Cn normalisations, and the table of the four moment/rate conventions); "Stability
  derivatives" (ST = stability-axis derivatives, SB = body-axis ones); "CONTROL" keyword (the gain is in
  degrees of deflection per unit control variable, + deflection by the right-hand rule about the hinge
  vector); "Run-Case Save File" (the mass, c.g. and inertias AVL computes from the SuperGee sample file).
* AVL's ``aoutput.f`` (repositories machinaut/avl and joanibal/pyAVL, file src/aoutput.f): the FORMAT
  statements of OUTTOT (the total-forces header: Sref/Cref/Bref G12.5, Alpha/Beta F10.5, Mach F10.3, the
  control deflections ``name = value``) and of DERMATS (the ST matrix: F11.6 values, control columns headed
  ``name dK`` with keys ``CLdK`` ... ``CDffdK``, ``edK``, then ``Neutral point  Xnp =`` and ``Clb Cnr / Clr Cnb
  =``, each printed only when its denominator is not ~0); and GETSA, which sets the printed orientation: DIR =
  -1 "Standard axis orientation,  X fwd, Z down" or DIR = +1 "Geometric axis orientation,  X aft, Z up".
* AVL's ``amass.f`` (joanibal/pyAVL src/amass.f), SUBROUTINE MASGET: how the .mass file is really read.
* AVL's ``aero.f`` (joanibal/pyAVL src/aero.f), SUBROUTINE VINFAB: beta is "positive wind on right cheek
  facing fwd" and alpha positive nose up: the usual definitions.
* A real ST output, .mass and .run from one public project (bernhardpg/vtol-system-identification,
  avl_model/avl_outputs/stability_derivatives, avl_model/avl_model/vtol.mass and vtol.run), used as a test case.

The sign conventions, checked against DERMATS/GETSA and the Output section (not assumed):

* AVL's stability axes are its geometry axes turned by alpha about y, x' along the freestream projected on the
  plane of symmetry. These are stabcli's stability axes; the rates p', q', r' in the ST matrix are
  stability-axis rates normalised p'b/2V, q'c/2V, r'b/2V, as stabcli's are.
* DERMATS multiplies Cl', Cn' and the rates p', r' by DIR. With the "Standard" orientation (DIR = -1, the
  default in AVL) Cl' and p' are about the forward x axis (positive right wing down) and Cn' and r' about the
  downward z axis (positive nose right): stabcli's convention. Cm and q (about y, right) are nose-up positive
  in either orientation; CL is positive up, CD positive aft, CY positive to the right; alpha and beta (per
  radian) have the usual signs. With the "Geometric" orientation the printed Cla, Clb, Cna, Cnb, CLp, CLr,
  CYp, CYr, Cmp, Cmr, Clq, Cnq (and CDp, CDr if printed) and the control Cl, Cn derivatives carry the opposite
  sign; ``to_yaml`` flips them back (Clp, Clr, Cnp, Cnr and the spiral ratio are the same in both).
* Control derivatives are per unit control variable, which is per degree of deflection for a CONTROL gain of 1
  (avl_doc.txt, CONTROL); they are converted to per radian (x 180/pi). Their sign follows the user's hinge
  vector and SgnDup in the .avl file, which the ST output does not show.

The readers are in their own modules, re-exported here: ``avl_st`` (the ST output, ``AvlError``) and
``avl_mass`` (the .mass file); this module writes the stabcli file (``to_yaml``).
"""

from __future__ import annotations

import json
import math

from . import yaml_number
from .avl_mass import parse_mass
from .avl_st import _DIR_SIGNED, _DIR_SIGNED_CONTROL, AvlError, parse_st

__all__ = ["AvlError", "parse_mass", "parse_st", "to_yaml"]

DEG = 180.0 / math.pi  # per degree -> per radian


# --- the stabcli file ---------------------------------------------------------------------------------------
# stabcli coefficient <- AVL ST name (stability axes, per radian, rates p'b/2V, q'c/2V, r'b/2V)
_COEFFS = (
    ("CL", "CLtot"),
    ("CD", "CDtot"),
    ("CL_alpha", "CLa"),
    ("CD_alpha", "CDa"),  # not printed by AVL 3.3x's ST
    ("Cm_alpha", "Cma"),
    ("CL_q", "CLq"),
    ("Cm_q", "Cmq"),
    ("CY_beta", "CYb"),
    ("Cl_beta", "Clb"),
    ("Cn_beta", "Cnb"),
    ("CY_p", "CYp"),
    ("Cl_p", "Clp"),
    ("Cn_p", "Cnp"),
    ("CY_r", "CYr"),
    ("Cl_r", "Clr"),
    ("Cn_r", "Cnr"),
)
# AVL derivatives with no place in stabcli's decoupled (symmetric-aircraft) model
_CROSS = (
    "CLb",
    "CYa",
    "Cla",
    "Cmb",
    "Cna",
    "CLp",
    "CLr",
    "CYq",
    "Clq",
    "Cmp",
    "Cmr",
    "Cnq",
    "CDb",
    "CDp",
    "CDq",
    "CDr",
)
# control role -> (stabcli key, AVL derivative) ; AVL control names accepted for the role (any case)
_ROLES = {
    "elevator": (("CL_de", "CL"), ("Cm_de", "Cm"), ("CD_de", "CD")),
    "aileron": (("Cl_da", "Cl"), ("Cn_da", "Cn")),
    "rudder": (("CY_dr", "CY"), ("Cl_dr", "Cl"), ("Cn_dr", "Cn")),
}
_SMALL = 1e-4  # |derivative| below this is AVL's printed round-off of zero


def _f(x: float) -> str:
    """A number for the YAML file: 10 significant digits, always readable as a float."""
    try:
        return yaml_number(x, 10)
    except ValueError as exc:
        raise AvlError(str(exc)) from None


def _standard(st: dict) -> tuple[dict, dict, list[str]]:
    """The ST values and control derivatives in AVL's 'Standard' orientation (stabcli's signs)."""
    values, controls = dict(st["values"]), {k: dict(v) for k, v in st["control_derivatives"].items()}
    flipped: list[str] = []
    if st["axes"] == "geometric":
        for key in values:
            if key in _DIR_SIGNED:
                values[key] = -values[key]
                flipped.append(key)
        for name, d in controls.items():
            for q in d:
                if q in _DIR_SIGNED_CONTROL:
                    d[q] = -d[q]
                    flipped.append(f"{q} of {name}")
    return values, controls, flipped


def _role(name: str) -> str | None:
    from ..core.vlm.stability import role

    return role(name)


def to_yaml(
    st: dict,
    mass: dict | None,
    *,
    name: str,
    source: str,
    density: float | None = None,
    speed: float | None = None,
) -> str:
    """The text of a stabcli aircraft file (SI) from ``parse_st`` and ``parse_mass`` results.

    ``density`` [kg/m^3] overrides the .mass file's ``rho``; ``speed`` [m/s] (true airspeed) is needed because
    the ST output holds no velocity. Raises AvlError when either is missing. Without a .mass file the reference
    lengths are written as printed (AVL's length unit is known only from the .mass file's Lunit) and there is no
    ``mass`` section, which stabcli needs before it can analyse the file: the comments say so.
    Every conversion and every value left out is recorded in comments at the top of the text.
    """
    v, ctrl, flipped = _standard(st)
    notes: list[str] = []
    warn: list[str] = []
    note = notes.append

    note(
        f"Imported by stabcli.importers.avl from AVL's stability-derivative (ST) output {st['source']}"
        + (f", run case '{st['run_case']}'" if st.get("run_case") else "")
        + (f", configuration '{st['configuration']}'" if st.get("configuration") else "")
        + "."
    )
    if mass is not None:
        note("Mass, c.g. and inertias: AVL .mass file, totalled as AVL's MASGET (amass.f) does.")

    # -- axes and signs
    if st["axes"] == "standard":
        note(
            "Axes: AVL printed 'Standard axis orientation, X fwd, Z down' (its default): its stability-axis "
            "Cl', Cn', p', r' are about x forward / z down, roll right-wing-down, yaw nose-right positive, Cm "
            "and q nose-up, beta wind-from-the-right, as in stabcli: no sign changed."
        )
    else:
        note(
            "Axes: AVL printed 'Geometric axis orientation, X aft, Z up': its Cl', Cn', p', r' are about x aft / "
            "z up, so these were negated to stabcli's x forward / z down (AVL aoutput.f, DIR in DERMATS): "
            + ", ".join(flipped)
            + "."
        )
    note(
        "aero: AVL's stability axes (x' along the freestream in the plane of symmetry, tilted by alpha from the "
        "body axes) are stabcli's; derivatives per radian, rates p'b/2V, q'c/2V, r'b/2V as in stabcli."
    )

    # -- units
    if mass is not None:
        lu = mass["units"]["Lunit"]
        L = lu["si"]
        note(
            f"Lengths: AVL Lunit = {_f(lu['value'])} {lu['name']} = {_f(L)} m (from the .mass file): Sref x "
            f"{_f(L * L)}, Bref and Cref x {_f(L)}."
        )
        mu = mass["units"]["Munit"]
        note(
            f"Masses: Munit = {_f(mu['value'])} {mu['name']} = {_f(mu['si'])} kg; inertias x Munit Lunit^2 "
            f"= {_f(mu['si'] * L * L)}."
        )
        for text in mass.get("notes", []):
            note(text[0].upper() + text[1:] + ".")
    else:
        L = 1.0
        warn.append(
            "No .mass file: AVL's length unit (Lunit) is unknown. Sref, Bref, Cref are written as AVL "
            "printed them and taken to be metres; convert them if the .avl file is not in metres."
        )
    S, b, c = v["Sref"] * L * L, v["Bref"] * L, v["Cref"] * L

    # -- flight condition
    rho = density if density is not None else (mass or {}).get("rho")
    if rho is None:
        raise AvlError(
            "the air density is needed: AVL's ST output has none; give it (--density [kg/m^3]) or a .mass "
            "file with a 'rho' line"
        )
    if not (math.isfinite(rho) and rho > 0):
        raise AvlError(f"density = {rho!r}, expected a positive number of kg/m^3")
    if density is not None:
        note(
            f"Density {_f(rho)} kg/m^3: given to the importer"
            + (" (overrides the .mass file's rho)." if mass and mass.get("rho") is not None else ".")
        )
    else:
        note(f"Density {_f(rho)} kg/m^3: the .mass file's rho (in its named units, converted to SI).")
    if speed is None:
        hint = ""
        if mass is not None and v["CLtot"] > 0:
            g = mass.get("g") or 9.80665
            level = math.sqrt(2 * mass["mass"] * g / (rho * S * v["CLtot"]))
            hint = f" (level flight at AVL's CLtot = {v['CLtot']:g} would be {level:.4g} m/s)"
        raise AvlError(
            f"the true airspeed is needed: AVL's ST output has none; give the speed (--speed [m/s]){hint}"
        )
    if not (math.isfinite(speed) and speed > 0):
        raise AvlError(f"speed = {speed!r}, expected a positive number of m/s")
    note(f"Speed {_f(speed)} m/s: given to the importer (AVL's ST output has no velocity).")
    note(
        f"Mach {v['Mach']:g} (AVL's Prandtl-Glauert Mach) is not written: stabcli takes speed or mach, not "
        "both, and mach would need an altitude."
    )
    note(
        f"alpha_deg = AVL Alpha {v['Alpha']:g} deg, the angle between the freestream and AVL's x axis, which is "
        "the body x axis below; gamma_deg is not known from AVL (default 0)."
    )
    if abs(v["Beta"]) > 1e-9:
        warn.append(f"AVL's run case has Beta = {v['Beta']:g} deg; stabcli linearises about symmetric flight.")
    rates = {k: v[k] for k in ("pb/2V", "qc/2V", "rb/2V") if abs(v.get(k, 0.0)) > 1e-9}
    if rates:
        warn.append(
            "AVL's run case has nonzero rates ("
            + ", ".join(f"{k} = {x:g}" for k, x in rates.items())
            + "); stabcli linearises about steady straight flight."
        )

    # -- coefficients
    coeffs: list[tuple[str, float, str]] = []
    for key, avl in _COEFFS:
        if avl in v:
            coeffs.append((key, v[avl], avl))
    missing = [key for key, avl in _COEFFS if avl not in v]
    note("Per radian as printed: " + ", ".join(f"{k} = {a}" for k, _, a in coeffs if k not in ("CL", "CD")) + ".")
    left_out = [
        *(f"{k} (AVL's ST output has no {a})" for k, a in _COEFFS if k in missing),
        "CL_alphadot, Cm_alphadot (AVL is quasi-steady: no alpha-dot derivatives)",
        "CL_u, CD_u, Cm_u (AVL's ST output has no speed or Mach derivatives)",
        "CT_u (no thrust model in AVL: stabcli's constant-thrust default)",
    ]
    note("Not available, left out (stabcli takes them as 0): " + "; ".join(left_out) + ".")
    note(
        "CL = CLtot, CD = CDtot of the run case"
        + (f" (CDtot includes AVL's profile drag CDvis = {v['CDvis']:g})." if "CDvis" in v else ".")
    )
    cross = [(k, v[k]) for k in _CROSS if k in v and abs(v[k]) >= _SMALL]
    if cross:
        warn.append(
            "AVL coupling derivatives with no place in stabcli's symmetric model, dropped: "
            + ", ".join(f"{k} = {x:g}" for k, x in cross)
            + "."
        )

    # -- controls
    control_lines: list[str] = []
    taken: dict[str, str] = {}
    unmapped: list[str] = []
    for cname in st["controls"]:
        d = ctrl[cname]
        role = _role(cname)
        if role is None:
            unmapped.append(cname)
            continue
        if role in taken:
            raise AvlError(f"controls '{taken[role]}' and '{cname}' both look like the {role}; rename one in AVL")
        taken[role] = cname
        for key, q in _ROLES[role]:
            if q == "CD" and "CD" not in d:
                if "CDff" not in d:
                    continue
                q = "CDff"
                note(
                    f"CD_de = Trefftz-plane drag derivative CDff of '{cname}' (AVL 3.3x prints no near-field "
                    "CD control derivative; profile-drag change not included)."
                )
            control_lines.append(f"  {key}: {_f(d[q] * DEG)}    # AVL {q}d of '{cname}' {d[q]:g} /deg x 180/pi")
        used = {qq for _, qq in _ROLES[role]} | {"e", "CDff"}
        other = [q for q in d if q not in used and abs(d[q] * DEG) >= _SMALL]
        if other:
            warn.append(
                f"Control '{cname}' ({role}): AVL's "
                + ", ".join(f"{q}d = {d[q]:g}/deg" for q in other)
                + " have no stabcli key and are left out."
            )
    if control_lines:
        note(
            "Control derivatives: AVL's are per degree of control variable (per degree of deflection for a "
            "CONTROL gain of 1), converted to per radian (x 180/pi = 57.29578); signs as the .avl file's hinge "
            "vectors and SgnDup define them."
        )
    for cname in unmapped:
        d = ctrl[cname]
        warn.append(
            f"AVL control '{cname}' is not an elevator, aileron or rudder by name; not imported. Its "
            "derivatives per radian: " + ", ".join(f"{q}d = {_f(x * DEG)}" for q, x in d.items()) + "."
        )
    defl = {k: x for k, x in st.get("deflections_deg", {}).items() if abs(x) > 0}
    if defl:
        note("Control settings of the run case (deg): " + ", ".join(f"{k} {x:g}" for k, x in defl.items()) + ".")

    # -- mass
    if mass is not None:
        ib = mass["inertia_body"]
        note(
            "Inertia: AVL's .mass axes are x aft, y right, z up; stabcli's body axes x forward, y right, z down "
            "(a half turn about y), so Ixz is unchanged (integral of x z dm either way; AVL's tensor holds "
            "-Ixz, its .run file lists it as Izx) and Ixx, Iyy, Izz too."
        )
        if abs(ib["Ixy"]) > 0 or abs(ib["Iyz"]) > 0:
            warn.append(
                f"Ixy = {ib['Ixy']:.4g}, Iyz = {ib['Iyz']:.4g} kg m^2 (body axes) are left out: stabcli's "
                "model is for a symmetric aircraft."
            )
        xcg, _, zcg = mass["cg_lunit"]
        xref, zref = v["Xref"], v.get("Zref", zcg)
        if abs(xcg - xref) > 1e-3 * v["Cref"] or abs(zcg - zref) > 1e-3 * v["Cref"]:
            warn.append(
                f"AVL's moments are about Xref, Zref = {xref:g}, {zref:g} Lunit but the .mass c.g. is at "
                f"x, z = {xcg:.6g}, {zcg:.6g} Lunit: Cm and Cn derivatives are not about the c.g. (set "
                "Xref/Zref to the c.g., e.g. with AVL's MSET, and run ST again)."
            )
        g = mass.get("g") or 9.80665
        q_bar = 0.5 * rho * speed**2
        cw = mass["mass"] * g / (q_bar * S)
        if abs(cw - v["CLtot"]) > 0.02 * max(abs(cw), 1e-9):
            warn.append(
                f"W/(q S) = {cw:.4g} at this speed and density, AVL's CLtot = {v['CLtot']:g}: the run case "
                "is not level flight at this speed (the file keeps CL = CLtot)."
            )
    else:
        warn.append(
            "No .mass file: no mass or inertia. stabcli needs a `mass:` section (mass, inertia) before "
            "it can analyse this file; add one by hand or import again with the .mass file."
        )
    if "Xnp" in v:
        note(
            f"AVL neutral point Xnp = {v['Xnp']:g} Lunit (Xref = {v['Xref']:g}); static margin "
            f"{(v['Xnp'] - v['Xref']) / v['Cref']:.4g} of Cref."
        )
    if "Clb Cnr / Clr Cnb" in v:
        note(
            f"AVL spiral-stability ratio Clb Cnr / Clr Cnb = {v['Clb Cnr / Clr Cnb']:g} (> 1 if spirally stable)."
        )

    # -- assemble
    out: list[str] = []
    for text in [*(f"WARNING: {w}" for w in warn), *notes]:
        out.extend(_comment(text))
    desc = [f"AVL run case '{st['run_case']}'" if st.get("run_case") else "AVL run case"]
    if st.get("configuration"):
        desc.append(f"configuration '{st['configuration']}'")
    desc.append(f"alpha {v['Alpha']:g} deg, Mach {v['Mach']:g}, V {speed:g} m/s")
    out += [
        f"name: {json.dumps(name)}",
        f"description: {json.dumps(', '.join(desc))}",
        f"source: {json.dumps(source)}",
        "units: SI",
        "",
        "reference:",
        f"  area: {_f(S)}     # AVL Sref {v['Sref']:g}"
        + (" Lunit^2" if mass else " (unit unknown, taken as m^2)"),
        f"  span: {_f(b)}     # AVL Bref {v['Bref']:g}" + (" Lunit" if mass else " (unit unknown, taken as m)"),
        f"  chord: {_f(c)}    # AVL Cref {v['Cref']:g}" + (" Lunit" if mass else " (unit unknown, taken as m)"),
        "",
    ]
    if mass is not None:
        ib = mass["inertia_body"]
        out += ["mass:", f"  mass: {_f(mass['mass'])}    # kg"]
        if mass.get("g") is not None:
            out.append(f"  gravity: {_f(mass['g'])}    # m/s^2, the .mass file's g")
        out += [
            "  inertia:",
            "    axes: body    # AVL geometry axes turned to x forward, z down (Ixz unchanged)",
            f"    Ixx: {_f(ib['Ixx'])}",
            f"    Iyy: {_f(ib['Iyy'])}",
            f"    Izz: {_f(ib['Izz'])}",
            f"    Ixz: {_f(ib['Ixz'])}",
            "",
        ]
    else:
        out += ["# mass:    (not available: no AVL .mass file was given)", ""]
    out += [
        "flight:",
        f"  speed: {_f(speed)}    # m/s",
        f"  density: {_f(rho)}    # kg/m^3",
        f"  alpha_deg: {_f(v['Alpha'])}    # AVL Alpha",
        "",
        "aero:",
        "  axes: stability",
        "  coefficients:",
    ]
    out += [f"    {key}: {_f(x)}    # AVL {avl}" for key, x, avl in coeffs]
    if control_lines:
        out += ["", "controls:", *control_lines]
    return "\n".join(out) + "\n"


def _comment(text: str, width: int = 110) -> list[str]:
    """``text`` as '#' comment lines of at most ``width`` characters."""
    lines, current = [], "#"
    for word in text.split():
        if len(current) + 1 + len(word) > width and current != "#":
            lines.append(current)
            current = "#  "
        current += " " + word if current not in ("#  ",) else word
    lines.append(current)
    return lines
