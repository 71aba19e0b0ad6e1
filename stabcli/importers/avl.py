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
"""

from __future__ import annotations

import json
import math
import re

from ..model.spec import FT, LBF
from . import yaml_number

__all__ = ["AvlError", "parse_mass", "parse_st", "to_yaml"]

DEG = 180.0 / math.pi  # per degree -> per radian


class AvlError(Exception):
    """An AVL file that cannot be read, or an import that lacks what it needs.

    ``line`` is the 1-based line of the file where the problem is (for a missing value: the first line of the
    block that should hold it), or None when the problem is not in a file (a missing ``density`` argument)."""

    def __init__(self, message: str, line: int | None = None, source: str | None = None):
        self.message, self.line, self.source = message, line, source
        where = f"{source or ''}{':' if source and line else ''}{line if line else ''}"
        super().__init__(f"{where}: {message}" if where else message)


# --- numbers ------------------------------------------------------------------------------------------------
# A Fortran F/G/E-format number (D exponents too). AVL's fields are fixed width, so a negative number can touch
# the "=" ("Zref =-0.43000E-01" in a G12.5 field); the number must end at a blank, "|", "(" or the line's end.
_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?"
_NUM_AT = re.compile(rf"({_NUM})(?=$|[\s|(),])")
_KEY_EQ = re.compile(r"([A-Za-z][\w'/]*)\s*=\s*")
_SPIRAL = re.compile(r"Clb\s+Cnr\s*/\s*Clr\s+Cnb\s*=\s*(\S+)")
_ORIENT = re.compile(r"\b(Standard|Geometric)\s+axis\s+orientation", re.IGNORECASE)
_CONTROL_KEY = re.compile(r"^(CDff|CL|CY|CD|Cl|Cm|Cn|e)d(\d+)$")
_SINGLE_PAIR = re.compile(rf"^\s*(\S+)\s*=\s*({_NUM})\s*$")


def _number(text: str) -> float | None:
    m = _NUM_AT.match(text)
    if m is None:
        return None
    value = float(m.group(1).replace("D", "E").replace("d", "e"))
    return value if math.isfinite(value) else None


# --- the ST output --------------------------------------------------------------------------------------------
# Always printed by OUTTOT + DERMATS (aoutput.f), so their absence means a damaged or foreign file.
_REQUIRED_TOTALS = ("Sref", "Cref", "Bref", "Xref", "Alpha", "Beta", "Mach", "CLtot", "CDtot")
_REQUIRED_DERIVS = tuple(
    f"{force}{var}" for force in ("CL", "CY", "Cl", "Cm", "Cn") for var in ("a", "b", "p", "q", "r")
)
# Printed multiplied by DIR (DERMATS and OUTTOT): opposite sign in the "Geometric" orientation.
_DIR_SIGNED = frozenset(
    {"Cla", "Clb", "Cna", "Cnb", "CLp", "CLr", "CYp", "CYr", "Cmp", "Cmr", "Clq", "Cnq", "CDp", "CDr"}
    | {"CXtot", "CZtot", "Cltot", "Cntot", "Cl'tot", "Cn'tot", "pb/2V", "rb/2V", "p'b/2V", "r'b/2V"}
)
_DIR_SIGNED_CONTROL = frozenset({"Cl", "Cn"})


def parse_st(text: str, source: str = "<st>") -> dict:
    """Read the text of AVL's stability-derivative output (OPER command ``ST``, usually saved as ``.st``).

    Returns a dict of plain values::

        {"source": source, "axes": "standard" | "geometric",    # the orientation line AVL printed
         "configuration": str | None, "run_case": str | None,
         "values": {AVL name: float},       # every "name = number" as printed: CLa (lift slope) and Cla (roll
                                            # moment) are different keys; controls as printed (CLd01 or CLd1)
         "lines": {AVL name: line},         # 1-based line of each value
         "controls": [names],               # in AVL's order: controls[k - 1] is control dK
         "control_derivatives": {name: {"CL": .., "CY": .., "Cl": .., "Cm": .., "Cn": .., "CDff": .., "e": ..}},
                                            # per unit control variable (per degree), as printed
         "deflections_deg": {name: float},  # the control settings of the run case
         "suffix": "d01" | "d1" | None}     # how the control index was printed (AVL 3.36+ / older)

    ``Xnp`` and the spiral ratio (key ``"Clb Cnr / Clr Cnb"``) are present only when AVL printed them.
    Raises AvlError(message, line) for text that is not an ST output or lacks a value ST always prints.
    """
    lines = text.splitlines()
    n_lines = len(lines)
    if not any(line.strip() for line in lines):
        raise AvlError("the file is empty, expected AVL's ST (stability derivative) output", 1, source)

    def find_all(needle: str) -> list[int]:
        return [i + 1 for i, line in enumerate(lines) if needle in line]

    totals_at = find_all("Vortex Lattice Output")
    stab_at = find_all("Stability-axis derivatives")
    body_at = find_all("Geometry-axis derivatives") + find_all("Body-axis derivatives")
    if not stab_at:
        if body_at:
            raise AvlError(
                "this is AVL's body-axis derivative output (command SB); stabcli reads the stability-axis "
                "derivatives of command ST",
                body_at[0],
                source,
            )
        what = "total forces only (command FT?)" if totals_at else "no 'Stability-axis derivatives...' line"
        raise AvlError(f"not an AVL ST (stability derivative) output: {what}", 1, source)
    if len(stab_at) > 1 or len(totals_at) > 1 or body_at:
        again = sorted((stab_at[1:] if len(stab_at) > 1 else []) + totals_at[1:] + body_at)[0]
        raise AvlError(
            "a second AVL output starts here; one file must hold one run case's ST output",
            again,
            source,
        )
    stab_line = stab_at[0]
    totals_line = totals_at[0] if totals_at else 1

    orient = [(i + 1, m.group(1).lower()) for i, line in enumerate(lines) if (m := _ORIENT.search(line))]
    if not orient:
        raise AvlError(
            "no 'Standard axis orientation' or 'Geometric axis orientation' line: the signs of Cl, Cn, p and r "
            "cannot be known without it",
            totals_line,
            source,
        )
    axes = orient[0][1]

    configuration = run_case = None
    skip: set[int] = set()
    for i, line in enumerate(lines):
        m = re.match(r"^\s*(Configuration|Run case)\s*:\s*(.*?)\s*$", line)
        if m:
            skip.add(i + 1)
            if m.group(1) == "Configuration":
                configuration = m.group(2)
            else:
                run_case = m.group(2)

    # control names: DERMATS heads the control columns "name dK" (FORMAT 4X,A12,' d',I1 / I2.2)
    names: dict[int, str] = {}
    name_line: dict[int, int] = {}
    for i in range(stab_line, n_lines):
        tokens = lines[i].split()
        if tokens and len(tokens) % 2 == 0 and all(re.fullmatch(r"d\d+", t) for t in tokens[1::2]):
            for label, index in zip(tokens[::2], tokens[1::2], strict=True):
                k = int(index[1:])
                if k in names:
                    raise AvlError(f"control index d{k} is listed twice", i + 1, source)
                names[k], name_line[k] = label, i + 1
            skip.add(i + 1)

    # the run case's control settings: "   name = value" lines in the total-forces block (OUTTOT FORMAT 231),
    # in the same order as the controls; DERMATS prints only 12 characters of a name, OUTTOT all 16.
    deflections: dict[int, float] = {}
    cursor = totals_line
    for k in sorted(names):
        label = names[k]
        for i in range(cursor, stab_line - 1):
            m = _SINGLE_PAIR.match(lines[i])
            if m and (m.group(1) == label or (len(label) >= 12 and m.group(1).startswith(label))):
                names[k] = m.group(1)
                deflections[k] = float(m.group(2).replace("D", "E").replace("d", "e"))
                skip.add(i + 1)
                cursor = i + 1
                break

    values: dict[str, float] = {}
    where: dict[str, int] = {}

    def put(key: str, raw: str, n: int):
        value = _number(raw)
        if value is None:
            token = raw.split()[0] if raw.split() else ""
            why = " (a Fortran field overflow)" if token.startswith("*") else ""
            raise AvlError(f"{key} = {token!r} is not a finite number{why}", n, source)
        if key in values:
            raise AvlError(
                f"{key} is given twice (lines {where[key]} and {n}); one file must hold one run case",
                n,
                source,
            )
        values[key], where[key] = value, n

    for i, line in enumerate(lines):
        n = i + 1
        if n in skip:
            continue
        m = _SPIRAL.search(line)
        if m:  # "Clb Cnr / Clr Cnb  =  0.15": one value, and its "Cnb =" must not be read as Cnb
            put("Clb Cnr / Clr Cnb", line[m.start(1) :], n)
            line = line[: m.start()] + " " * (m.end() - m.start()) + line[m.end() :]
        for m in _KEY_EQ.finditer(line):
            put(m.group(1), line[m.end() :], n)

    for key in _REQUIRED_TOTALS:
        if key not in values:
            raise AvlError(
                f"{key} not found: AVL's ST output always prints it in the total-forces block", totals_line, source
            )
    for key in _REQUIRED_DERIVS:
        if key not in values:
            raise AvlError(
                f"{key} not found: AVL's ST output always prints it after 'Stability-axis derivatives...'",
                stab_line,
                source,
            )
    for key in ("Sref", "Cref", "Bref"):
        if values[key] <= 0:
            raise AvlError(f"{key} = {values[key]:g}, expected a positive reference size", where[key], source)

    # control derivatives, by control index
    per_control: dict[int, dict[str, float]] = {}
    suffix = None
    for key, value in values.items():
        m = _CONTROL_KEY.match(key)
        if not m:
            continue
        k = int(m.group(2))
        if k not in names:
            raise AvlError(
                f"{key} belongs to control d{k}, but no column heading names control d{k}", where[key], source
            )
        per_control.setdefault(k, {})[m.group(1)] = value
        style = "d01" if len(m.group(2)) > 1 else "d1"
        suffix = suffix or style
    for k in sorted(names):
        got = per_control.get(k, {})
        missing = [q for q in ("CL", "CY", "Cl", "Cm", "Cn") if q not in got]
        if missing:
            raise AvlError(
                f"control '{names[k]}' (d{k}) has no {', '.join(q + 'd' for q in missing)} derivative",
                name_line[k],
                source,
            )
    controls = [names[k] for k in sorted(names)]
    if len(set(controls)) != len(controls):
        raise AvlError(
            f"two controls have the same name in {controls}; AVL prints 12 characters of each name",
            min(name_line.values()),
            source,
        )
    return {
        "source": source,
        "axes": axes,
        "configuration": configuration,
        "run_case": run_case,
        "values": values,
        "lines": where,
        "controls": controls,
        "control_derivatives": {names[k]: dict(per_control[k]) for k in sorted(names)},
        "deflections_deg": {names[k]: deflections[k] for k in sorted(names) if k in deflections},
        "suffix": suffix,
    }


# --- the .mass file -------------------------------------------------------------------------------------------
# SI value of the unit names AVL users write after "Lunit =", "Munit =", "Tunit =" (avl_doc.txt:
# "Lunit = 0.0254 m", "Munit = 0.001 kg", "Munit = 0.02835 kg" for ounces). Matched exactly, then ignoring case.
_SLUG = LBF / FT  # kg
_LENGTH_UNITS = {
    "m": 1.0,
    "meter": 1.0,
    "meters": 1.0,
    "metre": 1.0,
    "metres": 1.0,
    "cm": 0.01,
    "mm": 0.001,
    "km": 1000.0,
    "in": 0.0254,
    "inch": 0.0254,
    "inches": 0.0254,
    "ft": FT,
    "foot": FT,
    "feet": FT,
}
_MASS_UNITS = {
    "kg": 1.0,
    "g": 0.001,
    "gram": 0.001,
    "grams": 0.001,
    "gm": 0.001,
    "slug": _SLUG,
    "slugs": _SLUG,
    "lb": 0.45359237,
    "lbm": 0.45359237,
    "oz": 0.028349523125,
}
_TIME_UNITS = {
    "s": 1.0,
    "sec": 1.0,
    "second": 1.0,
    "seconds": 1.0,
    "ms": 0.001,
    "min": 60.0,
    "h": 3600.0,
    "hr": 3600.0,
}
_UNIT_TABLES = {"Lunit": _LENGTH_UNITS, "Munit": _MASS_UNITS, "Tunit": _TIME_UNITS}
_COLUMNS = ("mass", "x", "y", "z", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


def _floats(text: str, n: int, what: str) -> list[float]:
    out = []
    for token in text.split():
        value = _number(token)
        if value is None or _NUM_AT.fullmatch(token) is None:
            raise AvlError(f"{what}: {token!r} is not a number (AVL would ignore this line as a bad data line)", n)
        out.append(value)
    return out


def parse_mass(text: str) -> dict:
    """Read an AVL ``.mass`` file and total it as AVL's MASGET (amass.f) does, then convert to SI.

    Rows are ``mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]]`` (a missing column is 0), each item's inertias about its
    own c.g.; a ``*`` line (in column 1) sets the multipliers and a ``+`` line the adders of the columns of all
    rows that follow (column k is ``FAC[k]*value + ADD[k]``; a line with fewer numbers changes only the leading
    columns; defaults 1 and 0). Totals: mass, c.g., and the inertia tensor about the c.g. by the parallel-axis
    theorem, ``Ixx = sum(Ixx_i + m_i (y_i^2 + z_i^2)) - M (ycg^2 + zcg^2)``, ``Ixz = sum(Ixz_i + m_i x_i z_i)
    - M xcg zcg`` (products of inertia are integrals of x z dm, as in MASGET; AVL's tensor holds -Ixz).

    Returns (SI units: m, kg, kg m^2, m/s^2, kg/m^3)::

        {"units": {"Lunit": {"value": .., "name": .., "si": ..}, "Munit": {..}, "Tunit": {..}},
         "g": float | None, "rho": float | None,                  # None when the file has no such line
         "mass": float, "items": int,
         "cg": (x, y, z),                                          # AVL geometry axes (x aft, y right, z up)
         "cg_lunit": (x, y, z),                                    # the same in Lunit, to compare with Xref
         "inertia": {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"},   # about the c.g., AVL geometry axes
         "inertia_body": {...},                                    # about the c.g., stabcli body axes (below)
         "notes": [str]}                                           # assumptions made (e.g. no Tunit line)

    Body axes: AVL's geometry axes are x aft, y right, z up (avl_doc.txt, "Coordinate system"; "The geometry axes
    used in the xxx.mass file are exactly the same"); stabcli's body axes are x forward, y right, z down. The
    change is a half turn about y: x_b = -x, y_b = y, z_b = -z. So Ixx, Iyy, Izz are unchanged, Ixz_b = integral of
    (-x)(-z) dm = +Ixz (no sign change: stabcli's Ixz is the integral of x z dm, "so Ixx p' - Ixz r' = L"), and
    Ixy_b = -Ixy, Iyz_b = -Iyz.

    The length and mass scale of the data is Lunit and Munit: a value times the Lunit magnitude is in the unit
    named after it (``Lunit = 0.0254 m``). g and rho are in those *named* units (avl_doc.txt: "Must be in the unit
    names given above (i.e. m,kg,s)"), not in Lunit/Munit.
    """
    lines = text.splitlines()
    fac = [1.0] * 10
    add = [0.0] * 10
    units: dict[str, dict] = {}
    unit_line: dict[str, int] = {}
    consts: dict[str, float] = {}
    notes: list[str] = []
    s = {k: 0.0 for k in ("m", "mx", "my", "mz", "mxx", "myy", "mzz", "mxy", "mxz", "myz")}
    own = {k: 0.0 for k in ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")}
    items = 0

    for i, raw in enumerate(lines):
        n = i + 1
        line = raw.split("!", 1)[0]  # "Everything after and including a '!' is ignored"
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if stripped[0] in "*+" and line[0] not in "*+":
            raise AvlError(
                f"a '{stripped[0]}' line must start in column 1: AVL reads it there only (and would ignore "
                "this line as a bad data line)",
                n,
            )
        if line[0] in "*+":
            numbers = _floats(line[1:], n, "multiplier line" if line[0] == "*" else "adder line")
            if not 1 <= len(numbers) <= 10:
                raise AvlError(f"expected 1 to 10 numbers after '{line[0]}', found {len(numbers)}", n)
            target = fac if line[0] == "*" else add
            target[: len(numbers)] = numbers
            continue
        if "=" in line:
            key, _, rest = line.partition("=")
            # MASGET looks for these names in front of "=", in this order (so "gee = 9.81" is g, as in AVL)
            name = next((k for k in ("Lunit", "Munit", "Tunit", "g", "rho") if k in key), None)
            if name is None or not key.strip():
                raise AvlError(
                    f"unknown setting {key.strip()!r}: a .mass file has Lunit, Munit, Tunit, g and rho", n
                )
            tokens = rest.split()
            value = _number(tokens[0]) if tokens else None
            if value is None:
                raise AvlError(f"{name}: expected a number after '='", n)
            if name in _UNIT_TABLES:
                if value <= 0:
                    raise AvlError(f"{name} = {value:g}, expected a positive unit magnitude", n)
                unit = tokens[1] if len(tokens) > 1 else ""
                table = _UNIT_TABLES[name]
                factor = table.get(unit, table.get(unit.lower()))
                if factor is None:
                    raise AvlError(
                        f"{name}: unit name {unit or '(none)'!r} is not known, so its SI size is not; expected "
                        f"one of {', '.join(table)}",
                        n,
                    )
                units[name] = {"value": value, "name": unit, "si": value * factor, "name_si": factor}
                unit_line[name] = n
            else:
                consts[name] = value
            continue
        numbers = _floats(line, n, "data line")
        if not 4 <= len(numbers) <= 10:
            raise AvlError(
                f"a data line has mass x y z [Ixx Iyy Izz [Ixy Ixz Iyz]], found {len(numbers)} numbers", n
            )
        if len(numbers) == 8 and numbers[7] != 0.0:
            raise AvlError(
                "8 columns: avl_doc.txt's text lists the 8th as Ixz but AVL (amass.f, MASGET) reads columns 8-10 "
                "as Ixy Ixz Iyz; give all ten columns (Ixy Ixz Iyz) so there is no doubt",
                n,
            )
        r = numbers + [0.0] * (10 - len(numbers))
        mi, xi, yi, zi, *inertia = (fac[k] * r[k] + add[k] for k in range(10))
        s["m"] += mi
        s["mx"] += mi * xi
        s["my"] += mi * yi
        s["mz"] += mi * zi
        s["mxx"] += mi * xi * xi
        s["myy"] += mi * yi * yi
        s["mzz"] += mi * zi * zi
        s["mxy"] += mi * xi * yi
        s["mxz"] += mi * xi * zi
        s["myz"] += mi * yi * zi
        for key, value in zip(own, inertia, strict=True):
            own[key] += value
        items += 1

    end = max(len(lines), 1)
    if items == 0:
        raise AvlError("no mass data lines (mass x y z ...) found", end)
    if s["m"] <= 0:
        raise AvlError(f"the total mass is {s['m']:g}, expected a positive mass", end)
    for name, what in (("Lunit", "length"), ("Munit", "mass")):
        if name not in units:
            raise AvlError(
                f"no {name} line: the {what} unit of the file (and of the .avl geometry) is then unknown; "
                f"AVL itself would call it '{name}' with magnitude 1",
                end,
            )
    if "Tunit" not in units:
        units["Tunit"] = {"value": 1.0, "name": "s", "si": 1.0, "name_si": 1.0}
        notes.append("no Tunit line: the time unit is taken as 1 s (it only enters g)")

    m = s["m"]
    xcg, ycg, zcg = s["mx"] / m, s["my"] / m, s["mz"] / m
    I_file = {
        "Ixx": own["Ixx"] + s["myy"] + s["mzz"] - m * (ycg**2 + zcg**2),
        "Iyy": own["Iyy"] + s["mzz"] + s["mxx"] - m * (zcg**2 + xcg**2),
        "Izz": own["Izz"] + s["mxx"] + s["myy"] - m * (xcg**2 + ycg**2),
        "Ixy": own["Ixy"] + s["mxy"] - m * xcg * ycg,
        "Ixz": own["Ixz"] + s["mxz"] - m * xcg * zcg,
        "Iyz": own["Iyz"] + s["myz"] - m * ycg * zcg,
    }
    L, M = units["Lunit"]["si"], units["Munit"]["si"]
    inertia = {k: v * M * L**2 for k, v in I_file.items()}
    body = dict(inertia, Ixy=-inertia["Ixy"], Iyz=-inertia["Iyz"])  # x_b = -x, z_b = -z: Ixz unchanged
    # g and rho are in the named units (m, kg, s ...), without the Lunit/Munit magnitudes
    Ln, Mn, Tn = (units[k]["name_si"] for k in ("Lunit", "Munit", "Tunit"))
    g = consts["g"] * Ln / Tn**2 if "g" in consts else None
    rho = consts["rho"] * Mn / Ln**3 if "rho" in consts else None
    if g is None:
        notes.append("no g line (AVL's default is 1.0): gravity is left to stabcli's standard 9.80665 m/s^2")
    return {
        "units": units,
        "g": g,
        "rho": rho,
        "mass": m * M,
        "items": items,
        "cg": (xcg * L, ycg * L, zcg * L),
        "cg_lunit": (xcg, ycg, zcg),
        "inertia": inertia,
        "inertia_body": body,
        "notes": notes,
    }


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
_ROLE_NAMES = {
    "elevator": ("elevator", "elev", "ele"),
    "aileron": ("aileron", "ail", "ailerons"),
    "rudder": ("rudder", "rudd", "rud"),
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
    low = name.lower()
    return next((role for role, names in _ROLE_NAMES.items() if low in names), None)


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
