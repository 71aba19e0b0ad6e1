"""`stabcli linearize`, `linear` and `simulate`: the numerical linearization, the linear model (A, B) and the
time history."""

from __future__ import annotations

import io
import math

from .common import _table, csv_cell, num
from .modes import result_dict


# --- linearize ---------------------------------------------------------------------------------------------------
def linearize_dict(r) -> dict:
    """`modes` exactly as `stabcli modes --format json`, plus the matrices and how well the steps agree."""
    doc = result_dict(r.modes)
    doc["matrices"] = {s.motion: {"states": list(s.labels), "A": s.A.tolist()} for s in r.modes.systems}
    doc["steps"] = list(r.steps)
    doc["step_agreement"] = list(r.agreement)
    doc["difference_from_analytic"] = r.difference
    doc["equilibrium_residual"] = r.residual
    return doc


def linearize_columns(results) -> tuple[tuple[str, ...], list[list]]:
    """linearize's agreement as extra CSV columns (modes_csv ``extra``): one set per file."""
    head = ("max_difference_from_analytic", "step_agreement", "equilibrium_residual")
    return head, [[max(r.difference.values()), min(r.agreement), r.residual] for r in results]


def linearize_section(r) -> tuple:
    rows = [
        (f"steps {a:g} and {b:g}: max |dA| / max |A|", x, "")
        for a, b, x in zip(r.steps, r.steps[1:], r.agreement, strict=False)
    ]
    rows += [(f"{motion}: max |A - A_analytic| / max |A_analytic|", x, "") for motion, x in r.difference.items()]
    rows.append(("equilibrium residual of the reference state / g", r.residual, ""))
    return ("agreement", rows)


def linearize_table(r):

    t = _table("numerical linearization (central differences)", show_header=False)
    t.add_column("quantity")
    t.add_column("value", justify="right")
    for a, b, agree in zip(r.steps, r.steps[1:], r.agreement, strict=False):
        t.add_row(f"steps {a:g} and {b:g}: max |dA| / max |A|", num(agree, 3))
    for motion, diff in r.difference.items():
        t.add_row(f"{motion}: max |A - A_analytic| / max |A_analytic|", num(diff, 3))
    t.add_row("equilibrium residual of the reference state / g", num(r.residual, 3))
    return t


# --- the linear model (stabcli linear) ----------------------------------------------------------------------
LINEAR_NOTE = "dx/dt = A x + B u; x, u perturbations from the reference condition, SI units and radians"


def linear_dict(model) -> dict:
    """A and B of each motion with the state and input names and units (statespace.LinearModel)."""
    return {"file": model.file, "name": model.name, "convention": LINEAR_NOTE,
            "systems": [{"motion": s.motion, "states": list(s.states), "state_units": list(s.state_units),
                         "inputs": list(s.inputs), "input_units": list(s.input_units), "A": s.A.tolist(),
                         "B": s.B.tolist()} for s in model.systems]}  # fmt: skip


def linear_csv(models) -> str:
    """Every entry of A and B, one per row: d(row)/dt [row_unit/s] per column [column_unit]."""
    import csv

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["file", "motion", "matrix", "row", "row_unit", "column", "column_unit", "value"])
    for model in models:
        for s in model.systems:
            for matrix, M, cols, col_units in (("A", s.A, s.states, s.state_units),
                                               ("B", s.B, s.inputs, s.input_units)):  # fmt: skip
                for i, (row, row_unit) in enumerate(zip(s.states, s.state_units, strict=True)):
                    for j, (col, col_unit) in enumerate(zip(cols, col_units, strict=True)):
                        w.writerow([model.file, s.motion, matrix, row, row_unit, col, col_unit, csv_cell(M[i, j])])
    return buf.getvalue()


def linear_mat(model) -> bytes:
    """The model as a MATLAB .mat file (scipy.io, imported only here): one struct per motion with A, B, states,
    state_units, inputs, input_units (cell arrays of text); in MATLAB `ss(longitudinal.A, longitudinal.B,
    eye(4), 0)`."""
    import numpy as np
    import scipy.io

    def cells(names):
        out = np.empty((len(names), 1), dtype=object)
        out[:, 0] = list(names)
        return out

    data = {"file": model.file, "name": model.name, "convention": LINEAR_NOTE}
    for s in model.systems:
        data[s.motion] = {"A": s.A, "B": s.B, "states": cells(s.states), "state_units": cells(s.state_units),
                          "inputs": cells(s.inputs), "input_units": cells(s.input_units)}  # fmt: skip
    buf = io.BytesIO()
    scipy.io.savemat(buf, data, oned_as="column")
    return buf.getvalue()


def linear_tables(model) -> list:
    """Per motion, A and B side by side: a row per state, a column per state and input."""
    from rich.markup import escape

    out = []
    for s in model.systems:
        t = _table(f"{escape(model.name)}  [dim]{escape(model.file)}[/dim]  {s.motion}: A | B",
                   caption=LINEAR_NOTE, caption_justify="left")  # fmt: skip
        t.add_column("d/dt")
        for name, unit in zip((*s.states, *s.inputs), (*s.state_units, *s.input_units), strict=True):
            t.add_column(escape(f"{name} [{unit}]"), justify="right", no_wrap=True)
        for i, (name, unit) in enumerate(zip(s.states, s.state_units, strict=True)):
            t.add_row(escape(f"{name} [{unit}]"), *(num(x) for x in (*s.A[i], *s.B[i])))
        out.append(t)
    return out


def linear_markdown(models) -> str:
    out = []
    for model in models:
        for s in model.systems:
            head = [f"{n} [{u}]" for n, u in zip((*s.states, *s.inputs), (*s.state_units, *s.input_units),
                                                   strict=True)]  # fmt: skip
            out += [f"### {model.name} (`{model.file}`): {s.motion}", "", LINEAR_NOTE, "",
                    "| d/dt | " + " | ".join(head) + " |", "|" + "---|" * (len(head) + 1)]  # fmt: skip
            for i, (name, unit) in enumerate(zip(s.states, s.state_units, strict=True)):
                out.append(f"| {name} [{unit}] | " + " | ".join(num(x) for x in (*s.A[i], *s.B[i])) + " |")
            out.append("")
    return "\n".join(out)


# --- simulate ----------------------------------------------------------------------------------------------
SIM_UNITS = {"t": "s", "u": "m/s", "v": "m/s", "w": "m/s", "p": "rad/s", "q": "rad/s", "r": "rad/s", "phi": "rad",
             "theta": "rad", "psi": "rad", "x": "m", "y": "m", "h": "m", "V": "m/s", "alpha": "rad",
             "beta": "rad"}  # fmt: skip


def simulation_csv(r) -> str:
    """The time history: t, u, v, w, p, q, r, phi, theta, psi, x, y, h, V, alpha, beta (SI, radians); each header
    with its unit, e.g. `t [s]`."""
    cols = r.columns
    lines = [",".join(f"{k} [{SIM_UNITS[k]}]" for k in cols)]
    for row in zip(*cols.values(), strict=True):
        lines.append(",".join(repr(float(x)) for x in row))
    return "\n".join(lines) + "\n"


def simulation_dict(r) -> dict:
    return {"file": r.file, "name": r.name, "attitude": r.attitude, "dt": r.dt, "trim": r.trim,
            "time_history": {k: v.tolist() for k, v in r.columns.items()}}  # fmt: skip


def simulation_sections(r) -> list:
    c = r.columns
    trim = [("thrust", r.trim["thrust"], "N"),
            ("lift and drag coefficients CL, CD", f"{num(r.trim['CL'])}, {num(r.trim['CD'])}", ""),
            ("residual max |u', w', q'|", max(abs(x) for x in r.trim["residual"]), "SI")]  # fmt: skip
    what = "angle of attack" if r.trim["alpha_is_body"] else "angle of attack from the reference (no alpha_deg)"
    trim.insert(0, (what, math.degrees(r.trim["alpha"]), "deg"))
    if r.trim["elevator"] is not None:
        trim.insert(0, ("elevator (from the reference deflection)", math.degrees(r.trim["elevator"]), "deg"))
    rows = []
    d = 180 / math.pi
    for key, unit, k in (("V", "m/s", 1.0), ("alpha", "deg", d), ("beta", "deg", d), ("p", "deg/s", d),
                         ("q", "deg/s", d), ("r", "deg/s", d), ("phi", "deg", d), ("theta", "deg", d),
                         ("h", "m", 1.0)):  # fmt: skip
        v = c[key] * k
        span = f"{num(v[0])} -> {num(v[-1])} ({num(v.min())} / {num(v.max())})"
        rows.append((f"{key}: start -> end (min / max)", span, unit))
    run = [("simulated time", float(c["t"][-1]), "s"), ("step", r.dt, "s"), ("attitude", r.attitude, "")]
    return [("trim", trim), ("response", rows), ("run", run)]
