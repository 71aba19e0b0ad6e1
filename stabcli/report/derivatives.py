"""`stabcli derivatives`: every derivative and its source as tables, JSON, CSV, Markdown and an `aero:` block."""

from __future__ import annotations

import io
import math

from .common import _table, csv_cell, num

# --- stabcli derivatives ---------------------------------------------------------------------------------------
DERIVATIVE_PER = {
    "alpha": "1/rad", "beta": "1/rad", "de": "1/rad", "da": "1/rad", "dr": "1/rad", "u": "per u/V",
    "p": "per p b/2V", "r": "per r b/2V", "q": "per q c/2V", "alphadot": "per alphadot c/2V",
}  # fmt: skip


def derivative_unit(key: str) -> str:
    """What a stability-axis coefficient derivative is per (the file format's normalisation)."""
    return DERIVATIVE_PER.get(key.split("_", 1)[1] if "_" in key else "", "")


def derivatives_dict(ac, rows, est) -> dict:
    out = {"file": ac.file, "name": ac.name, "axes": "stability",
           "derivatives": [{"key": r.key, "value": r.value, "unit": derivative_unit(r.key), "source": r.source,
                            "lattice": r.lattice} for r in rows]}  # fmt: skip
    if est is not None:
        out["lattice"] = {"method": est.method, "alpha": est.alpha, "neutral_point": est.neutral_point,
                          "notes": list(est.notes)}  # fmt: skip
    return out


def derivatives_csv(results) -> str:
    import csv

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["file", "key", "value", "unit", "source", "lattice"])
    for ac, rows, _ in results:
        for r in rows:
            w.writerow([ac.file, r.key, csv_cell(r.value), derivative_unit(r.key), r.source, csv_cell(r.lattice)])
    return buf.getvalue()


def derivatives_tables(ac, rows, est) -> list:
    from rich.markup import escape

    notes = []
    if est is not None:
        notes = [f"lattice ({est.method}): trimmed alpha {num(math.degrees(est.alpha))} deg, neutral point "
                 f"{num(est.neutral_point)} m", *est.notes]  # fmt: skip
    t = _table(f"{escape(ac.name)}  [dim]{escape(ac.file)}[/dim]", caption=escape("\n".join(notes)) or None,
               caption_justify="left")  # fmt: skip
    for col in ("derivative", "value", "per", "lattice", "source"):
        t.add_column(col, justify="right" if col in ("value", "lattice") else "left", no_wrap=col != "source")
    for r in rows:
        t.add_row(r.key, num(r.value), derivative_unit(r.key), num(r.lattice), escape(r.source))
    return [t]


def derivatives_markdown(results) -> str:
    out = []
    for ac, rows, est in results:
        out += [f"### {ac.name} (`{ac.file}`)", "", "| derivative | value | per | lattice | source |",
                "|---|---|---|---|---|"]  # fmt: skip
        out += [f"| {r.key} | {num(r.value)} | {derivative_unit(r.key)} | {num(r.lattice)} | {r.source} |"
                for r in rows]  # fmt: skip
        out += [""] + [f"- {n}" for n in (est.notes if est is not None else ())] + [""]
    return "\n".join(out)


def derivatives_yaml(ac, rows, est) -> str:
    """An `aero:` (and `controls:`) block of the derivatives the analysis uses, each with its source as a
    comment, to paste into the file and freeze them."""
    from ..importers import yaml_number
    from ..sources import CONTROL_KEYS

    coeffs = [r for r in rows if r.value is not None and r.key not in CONTROL_KEYS]
    controls = [r for r in rows if r.value is not None and r.key in CONTROL_KEYS]

    def text(r) -> str:
        return yaml_number(float(f"{r.value:.10g}") + 0.0)  # 10 figures; no -0.0

    width = max((len(r.key) + len(text(r)) for r in rows if r.value is not None), default=0) + 2

    def line(indent: str, r) -> str:
        return f"{indent}{r.key}: {text(r)}".ljust(width + len(indent)) + f"  # {r.source}"

    out = [f"# {ac.name} ({ac.file}): stability-axis derivatives per radian (rates p b/2V, q c/2V, r b/2V,",
           "# alphadot c/2V; speed u/V), with where each comes from. Paste in place of the file's `aero:` (and",
           "# `controls:`) to freeze them."]  # fmt: skip
    out += [f"# lattice: {n}" for n in (est.notes if est is not None else ())]
    if ac.estimate is not None:  # the file's own derivatives are the lattice's: their axes are those of its trim
        alpha = float(f"{math.degrees(ac.estimate.alpha):.10g}")
        out += [f"# they are in the stability axes of the lattice's trim: give `flight: alpha_deg: {alpha}` with "
                "them (the inertias turn by it)"]  # fmt: skip
    out += ["aero:", "  axes: stability", "  coefficients:"] + [line("    ", r) for r in coeffs]
    if controls:
        out += ["controls:"] + [line("  ", r) for r in controls]
    return "\n".join(out) + "\n"
