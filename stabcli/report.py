"""The one place that formats: rich tables, JSON, CSV and Markdown from analysis results.

JSON keys follow docs/file-format.md exactly; all JSON values are SI (s, rad, 1/s).
"""

from __future__ import annotations

import cmath
import io
import itertools
import math
from typing import TYPE_CHECKING

from .errors import Problem

if TYPE_CHECKING:  # annotations only: importing analysis (numpy) would slow every error message down
    from .analysis import Mode, ModesResult

DASH = "—"
UNITS = {"velocity": "m/s", "angle": "rad", "rate": "rad/s", "length": "m", "rotation": "rad/s"}
DEFAULT_REFERENCE = {"longitudinal": "theta", "lateral": "phi"}
SYMBOLS = "ω_n ζ τ t_½ 2× — ± ∠ °"  # what the tables need from the output's encoding
ASCII_NAMES = {"ω": "omega", "ζ": "zeta", "τ": "tau", "½": "1/2", "×": "x", "—": "-", "–": "-", "±": "+/-",
               "∠": " <", "°": "deg", "≥": ">=", "≤": "<=", "…": "...", "→": "->", "²": "^2", "³": "^3",
               "α": "alpha", "β": "beta", "φ": "phi", "θ": "theta", "ψ": "psi", "μ": "mu", "ε": "eps",
               "η": "eta", "λ": "lambda", "σ": "sigma", "δ": "delta", "Δ": "Delta", "π": "pi", "·": "*",
               "─": "-", "′": "'", "’": "'"}  # fmt: skip


def encodable(stream) -> bool:
    """Whether ``stream`` can take the tables' symbols (ω_n, ζ, ...): false for a cp1252 or ASCII terminal."""
    try:
        SYMBOLS.encode(getattr(stream, "encoding", None) or "ascii")
    except (UnicodeEncodeError, LookupError):
        return False
    return True


def ascii_text(text: str) -> str:
    """``text`` in ASCII: the tables' symbols by name (ω_n -> omega_n, ζ -> zeta, ± -> +/-), accented letters
    without their accents, anything else '?'."""
    import unicodedata

    if text.isascii():
        return text
    out = []
    for ch in text:
        if ch.isascii():
            out.append(ch)
        elif ch in ASCII_NAMES:
            out.append(ASCII_NAMES[ch])
        else:
            base = unicodedata.normalize("NFKD", ch).encode("ascii", "ignore").decode()
            out.append(base or "?")
    return "".join(out)


def ascii_renderable(r):
    """A rich table (title, caption, headers, cells) or a text in ASCII (``ascii_text``), before it is laid out,
    so that the columns still line up."""
    if isinstance(r, str):
        return ascii_text(r)
    from rich.table import Table

    if isinstance(r, Table):
        if r.box is not None and not r.box.ascii:  # the house style in ASCII (rich would draw a framed grid)
            from rich.box import Box

            r.box = Box(ascii_text(str(r.box)), ascii=True)
        r.title = ascii_text(r.title) if isinstance(r.title, str) else r.title
        r.caption = ascii_text(r.caption) if isinstance(r.caption, str) else r.caption
        for column in r.columns:
            column.header = ascii_text(column.header) if isinstance(column.header, str) else column.header
            column._cells = [ascii_text(c) if isinstance(c, str) else c for c in column._cells]
    return r


def stacked(table) -> list:
    """A rich table too wide for the terminal as records instead (as psql's expanded display): per row, its first
    cell as a heading and the other columns as `header value` pairs below it, wrapped at the terminal's width
    and indented; the title first, the caption last. Nothing is cut off with an ellipsis."""
    from rich.padding import Padding
    from rich.text import Text

    out = [table.title, ""] if table.title else []
    headers = [c.header if isinstance(c.header, str) else "" for c in table.columns]
    for i, row in enumerate(table.rows):
        cells = [c._cells[i] if i < len(c._cells) else "" for c in table.columns]
        cells = [c if isinstance(c, str) else "" for c in cells]
        style = row.style or ""
        out.append(Text.from_markup(cells[0], style=f"bold {style}".strip()))
        pairs = [f"{h} {c}" for h, c in zip(headers[1:], cells[1:], strict=True) if c.strip()]
        if pairs:
            out.append(Padding(Text.from_markup(";  ".join(pairs), style=style), (0, 0, 0, 2)))
        if row.end_section:
            out.append("")
    if table.caption:
        out += ["", table.caption]
    return out


def strip_trailing(text: str) -> str:
    """``text`` without spaces at the ends of its lines (before any closing terminal style codes)."""
    import re

    return re.sub(r" +((?:\x1b\[[0-9;]*m)*)$", r"\1", text, flags=re.M)


def num(x: float | None, digits: int = 4, blank: str = DASH) -> str:
    """A number to ``digits`` significant figures; ``blank`` for a figure that does not apply."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return blank
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e6:
        return f"{x:.0f}" if abs(x) >= 10 ** (digits - 1) else f"{x:#.{digits}g}".rstrip(".")
    return f"{x:.{digits - 1}e}"


def eigenvalue(lam: complex | None, compact: bool = False) -> str:
    """'a ± bi' (a real root: 'a'; None: a dash); ``compact`` (tables) without the spaces."""
    if lam is None:
        return DASH
    if lam.imag == 0:
        return num(lam.real)
    return f"{num(lam.real)}{'±' if compact else ' ± '}{num(lam.imag)}i"


MAX_PROBLEMS = 50  # shown of a file's problems; a file with thousands has one mistake repeated


def problems_text(problems: list[Problem], outcome: str = "nothing was analysed") -> str:
    """One `error:` line per problem (the first MAX_PROBLEMS of them) and a summary with the count."""
    files = sorted({p.file for p in problems})
    lines = [f"error: {p}" for p in problems[:MAX_PROBLEMS]]
    n = len(problems)
    if n > MAX_PROBLEMS:
        lines.append(f"... and {n - MAX_PROBLEMS} more problems not shown (the first {MAX_PROBLEMS} are above)")
    lines.append(f"{n} problem{'s' if n > 1 else ''} in {', '.join(files)}; {outcome}.")
    return "\n".join(lines)


# --- mode shapes -----------------------------------------------------------------------------------------
def shape(mode: Mode, reference: str | None = None) -> tuple[str, list[tuple[str, float, float]]]:
    """Eigenvector components relative to one state: (reference label, [(label, magnitude, phase [rad])]).

    The reference is ``reference`` if given and it moves in this mode, else theta (longitudinal) or phi
    (lateral) if present and moving, else the state that takes part most."""
    from .model.states import canonical

    labels = mode.labels
    canon = [canonical(s) or s for s in labels]
    vec = mode.vector
    big = max(abs(x) for x in vec)
    order = [reference, DEFAULT_REFERENCE.get(mode.motion)]
    k = next(
        (canon.index(c) for c in order if c in canon and abs(vec[canon.index(c)]) > 1e-9 * big),
        max(range(len(vec)), key=lambda j: mode.participation[j]),
    )
    ref = vec[k]
    return labels[k], [(s, abs(x / ref), cmath.phase(x / ref)) for s, x in zip(labels, vec, strict=True)]


def state_unit(label: str) -> str:
    from .model.states import canonical, kind

    return UNITS[kind(canonical(label))]


# --- JSON ----------------------------------------------------------------------------------------------------
def criterion_dict(c) -> dict:
    """A criterion in JSON; a level's limits are [lower, upper] (null: none), or null where nothing reaches that
    level (what MIL-F-8785C does not permit)."""
    return {"name": c.name, "value": c.value, "level": c.level, "margin": c.margin, "note": c.note,
            "limits": {str(k): None if v is None else list(v) for k, v in c.limits.items()}}  # fmt: skip


def mode_dict(m: Mode, shapes: bool = False, reference: str | None = None, quality=None) -> dict:
    out = {
        "name": m.name,
        "motion": m.motion,
        "eigenvalue": [m.eigenvalue.real, m.eigenvalue.imag],
        "omega_n": m.omega_n,
        "zeta": m.zeta,
        "period": m.period,
        "time_to_half": m.time_to_half,
        "time_to_double": m.time_to_double,
        "time_constant": m.time_constant,
        "stable": m.stable,
    }
    if shapes:
        ref, comps = shape(m, reference)
        out["shape"] = {
            "reference": ref,
            "states": {s: {"magnitude": mag, "phase": ph} for s, mag, ph in comps},
        }
    if quality is not None:
        out["level"] = quality.level
        out["criteria"] = [criterion_dict(c) for c in quality.criteria]
    return out


def result_dict(r: ModesResult, shapes: bool = False, reference: str | None = None, nondim: bool = False) -> dict:
    f = r.flight
    extra = {"dimensionless": r.dimensionless._asdict()} if nondim and r.dimensionless else {}
    if r.notes:
        extra["notes"] = list(r.notes)
    if r.classification:
        cls, category, phase = r.classification
        extra["qualities"] = {"class": cls.upper(), "category": category.upper(), "standard": "MIL-F-8785C",
                              "phase": phase.upper() if phase else None}  # fmt: skip
    return {
        "file": r.file,
        "name": r.name,
        "flight": {
            "speed": f.speed,
            "density": f.density,
            "altitude": f.altitude,
            "mach": f.mach,
            "dynamic_pressure": f.dynamic_pressure,
        },
        "modes": [
            mode_dict(m, shapes, reference, q)
            for m, q in zip(r.modes, r.qualities or [None] * len(r.modes), strict=True)
        ],
    } | extra


# --- CSV and Markdown --------------------------------------------------------------------------------------
COLUMNS = (
    "mode",
    "eigenvalue [1/s]",
    "omega_n [rad/s]",
    "zeta",
    "period [s]",
    "time to half [s]",
    "time to double [s]",
    "time constant [s]",
)
TABLE_COLUMNS = ("mode", "eigenvalue", "ω_n", "ζ", "period", "t_½ or 2×", "τ")
TABLE_UNITS = (
    "eigenvalue [1/s], ω_n [rad/s]; period, time to half amplitude (2×: to double, unstable), time constant τ [s]"
)


def mode_row(m: Mode) -> list[str]:
    return [m.name, eigenvalue(m.eigenvalue)] + [
        num(x) for x in (m.omega_n, m.zeta, m.period, m.time_to_half, m.time_to_double, m.time_constant)
    ]


def half_or_double(half: float | None, double: float | None) -> str:
    """Time to half [s], or time to double marked 2×: one column of the terminal tables."""
    return num(half) if double is None else f"2× {num(double)}"


def table_row(m: Mode) -> list[str]:
    """A row of the terminal table."""
    return [
        m.name,
        eigenvalue(m.eigenvalue, compact=True),
        num(m.omega_n),
        num(m.zeta),
        num(m.period),
        half_or_double(m.time_to_half, m.time_to_double),
        num(m.time_constant),
    ]


# CSV headers carry the SI unit of their column (as the JSON): "name [unit]"; dimensionless ones the bare name
CSV_MODE_COLUMNS = ("mode", "motion", "eigenvalue_real [1/s]", "eigenvalue_imag [1/s]", "omega_n [rad/s]",
                    "zeta", "period [s]", "time_to_half [s]", "time_to_double [s]", "time_constant [s]",
                    "stable")  # fmt: skip
FIGURES = ("omega_n", "zeta", "period", "time_to_half", "time_to_double", "time_constant")


def csv_mode_cells(m: dict) -> list[str]:
    """The CSV_MODE_COLUMNS cells of a mode in its JSON form (mode_dict, or a sweep point's mode)."""
    figures = ("" if m[k] is None else repr(m[k]) for k in FIGURES)
    re, im = m["eigenvalue"]
    return [m["name"], m["motion"], repr(re), repr(im), *figures, str(m["stable"]).lower()]


DIMENSIONLESS_COLUMNS = ("mu", "i_xx", "i_yy", "i_zz", "time_scale [s]")


def modes_csv(results: list[ModesResult], shapes=False, reference=None, nondim=False, extra=None) -> str:
    """One row per mode; with flying qualities a `level` and a `criteria` column (name=value:level; ...), with
    ``shapes`` the reference state and each state's magnitude and phase, with ``nondim`` Kroo's mu and i's;
    ``extra`` (header, cells per result) adds columns of one file (e.g. linearize's agreement)."""
    judged = any(r.qualities for r in results)
    states = (
        list(dict.fromkeys(s for r in results for system in r.systems for s in system.labels)) if shapes else []
    )
    head = ["file", "aircraft", *CSV_MODE_COLUMNS] + (["level", "criteria"] if judged else [])
    head += ["shape_reference"] if shapes else []
    for s in states:
        head += [f"shape_{s}_magnitude [{state_unit(s)} per reference unit]", f"shape_{s}_phase [rad]"]
    head += list(DIMENSIONLESS_COLUMNS) if nondim else []
    head += list(extra[0]) if extra else []
    lines = [",".join(_csv_quote(head))]
    for k, r in enumerate(results):
        d = r.dimensionless._asdict() if nondim and r.dimensionless else {}
        tail = [csv_cell(d.get(c.split()[0])) for c in DIMENSIONLESS_COLUMNS] if nondim else []
        tail += [csv_cell(x) for x in extra[1][k]] if extra else []
        for m, q in zip(r.modes, r.qualities or [None] * len(r.modes), strict=True):
            cells = csv_mode_cells(mode_dict(m))
            if judged:
                criteria = (
                    "; ".join(f"{c.name}={num(c.value)}:{LEVEL_TEXT[c.level]}" for c in q.criteria) if q else ""
                )
                cells += [csv_cell(q.level if q else None), *_csv_quote([criteria])]
            if shapes:
                ref, comps = shape(m, reference)
                mine = {s: (mag, ph) for s, mag, ph in comps}
                cells.append(ref)
                cells += [csv_cell(x) for s in states for x in mine.get(s, (None, None))]
            lines.append(",".join(_csv_quote([r.file, r.name]) + cells + tail))
    return "\n".join(lines) + "\n"


def _csv_quote(cells: list[str]) -> list[str]:
    """Free text (a file or aircraft name) as a CSV cell."""
    import csv

    buf = io.StringIO()
    csv.writer(buf, lineterminator="").writerow(cells)
    return [buf.getvalue()]


def flight_line(r: ModesResult) -> str:
    f = r.flight
    parts = [
        ("V", f.speed, "m/s"),
        ("rho", f.density, "kg/m^3"),
        ("h", f.altitude, "m"),
        ("Mach", f.mach, ""),
        ("q", f.dynamic_pressure, "Pa"),
    ]
    return ", ".join(f"{k} = {num(v)} {u}".rstrip() for k, v, u in parts if v is not None)


def modes_markdown(results: list[ModesResult], nondim: bool = False) -> str:
    out = []
    for r in results:
        out += [f"### {r.name} (`{r.file}`)", "", flight_line(r), ""]
        level = ["level"] if r.qualities else []
        out.append("| motion | " + " | ".join([*COLUMNS, *level]) + " |")
        out.append("|" + "---|" * (len(COLUMNS) + 1 + len(level)))
        for m, q in zip(r.modes, r.qualities or [None] * len(r.modes), strict=True):
            cells = mode_row(m) + ([LEVEL_TEXT[q.level]] if q else [])
            out.append(f"| {m.motion} | " + " | ".join(cells) + " |")
        out.append("")
        if nondim and r.dimensionless:
            out.append(sections_markdown("", [dimensionless_section(r.dimensionless)]).removeprefix("### \n\n"))
    return "\n".join(out)


# --- rich tables -------------------------------------------------------------------------------------------
def _table(title: str | None, **options):
    """A rich table in the house style: title on the left, a rule under the header, no padding at the edges."""
    from rich import box
    from rich.table import Table

    return Table(title=title, title_justify="left", box=box.SIMPLE_HEAD, pad_edge=False, **options)


def modes_tables(results: list[ModesResult], shapes=False, reference=None, nondim=False) -> list:
    """Rich renderables: per file, a modes table grouped longitudinal/lateral, and shape tables."""
    from rich.markup import escape

    out = []
    for r in results:
        t = _table(
            f"{r.name}  [dim]{r.file}[/dim]",
            caption=escape("\n".join([flight_line(r), TABLE_UNITS, *r.notes])),
            caption_justify="left",
            padding=(0, 1, 0, 0),
        )
        for i, col in enumerate(TABLE_COLUMNS + (("level",) if r.qualities else ())):
            t.add_column(col, justify="left" if i < 2 else "right", no_wrap=True)
        motion = None
        for m in r.modes:
            if m.motion != motion:
                if motion is not None:
                    t.add_section()
                motion = m.motion
                t.add_row(f"[bold]{motion}[/bold]")
            style = "bold red" if m.eigenvalue.real > 0 else None  # unstable; a zero root is neutral
            row = table_row(m)
            if r.qualities:
                q = r.qualities[r.modes.index(m)]
                row.append(LEVEL_TEXT[q.level])
            t.add_row(*row, style=style)
        out.append(t)
        if r.qualities:
            out.append(criteria_table(r))
        if shapes:
            out.extend(shape_tables(r, reference))
        if nondim and r.dimensionless:
            out.extend(sections_tables("", [dimensionless_section(r.dimensionless)]))
    return out


LEVEL_TEXT = {1: "1", 2: "2", 3: "3", 4: ">3", None: DASH}


def level_failures(results: list[ModesResult], required: int) -> str | None:
    """The error line for `modes --require-level`: every mode worse than ``required``, or None."""
    short = [f"{r.file}: {q.name} (level {LEVEL_TEXT[q.level]})" for r in results for q in r.qualities
             if q.level is not None and q.level > required]  # fmt: skip
    return f"error: below Level {required}: " + "; ".join(short) if short else None


def criteria_table(r: ModesResult):
    """The MIL-F-8785C criteria behind each mode's level."""
    from rich.markup import escape

    cls, cat, phase = r.classification
    where = f"Category {cat.upper()}" + (f" ({phase.upper()})" if phase else "")
    t = _table(f"MIL-F-8785C, Class {cls.upper()}, {where}: level per criterion (>3: worse than Level 3; n/a: "
               "not permitted at that level); margin inside the limit that keeps the level")  # fmt: skip
    for col in ("mode", "criterion", "value", "level", "L1", "L2", "L3", "margin", "note"):
        t.add_column(col, justify="right" if col in ("value", "margin") else "left", no_wrap=col != "note")
    for q in r.qualities:
        if not q.criteria:
            t.add_row(q.name, DASH, DASH, DASH, "", "", "", "", "no MIL-F-8785C criterion for this mode")
        for c in q.criteria:
            bands = [_band(c.limits.get(k, (None, None))) for k in (1, 2, 3)]
            t.add_row(q.name, c.name, num(c.value), LEVEL_TEXT[c.level], *bands, num(c.margin), escape(c.note),
                      style="bold red" if c.level == 4 else None)  # fmt: skip
    return t


def _band(lims) -> str:
    if lims is None:
        return "n/a"
    lo, hi = lims
    if lo is None and hi is None:
        return "any"
    if hi is None:
        return f">= {num(lo, 3)}"
    if lo is None:
        return f"<= {num(hi, 3)}"
    return f"{num(lo, 3)}-{num(hi, 3)}"


def shape_tables(r: ModesResult, reference: str | None) -> list:
    from rich.markup import escape

    tables = []
    for system in r.systems:
        modes = [m for m in r.modes if m.labels == system.labels]
        if not modes:
            continue
        title = f"{system.motion} mode shapes: magnitude relative to the reference state ∠ phase"
        t = _table(title)
        t.add_column("mode")
        t.add_column("reference")
        for s in system.labels:
            t.add_column(escape(f"{s} [{state_unit(s)}]"), justify="right")
        for m in modes:
            ref, comps = shape(m, reference)
            cells = [f"{num(mag, 3)}∠{math.degrees(ph):.0f}°" for _, mag, ph in comps]
            t.add_row(m.name, ref, *cells)
        tables.append(t)
    return tables


# --- static stability, trim, scaling: key-value reports ---------------------------------------------------------
# Each is a list of sections (title, [(label, value, unit)]); tables, Markdown and CSV are drawn from it, so the
# three agree. Stations are shown in the file's length unit (as the user wrote them); JSON stays SI.
def _length(units: str, x: float | None) -> tuple[float | None, str]:
    """A length [m] in the file's ``units`` ('si' | 'imperial'), with the unit's name."""
    from .model.spec import LENGTH

    return (None if x is None else x / LENGTH.factor(units)), LENGTH.symbol(units)


def _station(units, label, x):
    value, unit = _length(units, x)
    return (label, value, unit)


def _derivative_rows(r) -> list:
    """The static margin of the derivatives (the one the modes go with), and how it compares with the geometry."""
    from .analysis import MARGIN_DISAGREEMENT

    d = r.derivatives
    rows = [("Cm_alpha (pitch stiffness)", d["cm_alpha"], "1/rad"),
            ("normal-force slope CL_alpha + CD", d["cn_alpha"], "1/rad")]  # fmt: skip
    if d["neutral_point"] is not None:
        rows.append(_station(r.units, "neutral point", d["neutral_point"]))
    rows.append(("static margin (the modes use this one)", d["static_margin"], "c"))
    if r.disagreement is not None:
        flag = f" (more than the {MARGIN_DISAGREEMENT:g} c flagged: check the geometry or the derivatives)"
        rows.append(("minus the geometry build-up's" + (flag if abs(r.disagreement) > MARGIN_DISAGREEMENT else ""),
                     r.disagreement, "c"))  # fmt: skip
    return rows


def static_sections(r) -> list:
    from .core.static import TYPICAL_MARGIN

    out = []
    if r.derivatives is not None:
        out.append(("from the derivatives", _derivative_rows(r)))
    s, cfg, u = r.static, r.config, r.units
    if s is not None:
        slopes = [
            (f"Mach number ({r.mach_source})", s.mach, ""),
            ("wing CL_alpha" + (" (given)" if cfg.cla_w_given else " (DATCOM, eta 0.97)"), s.cla_w, "1/rad"),
            ("isolated tail CL_alpha" + (" (given)" if cfg.cla_h_given else " (DATCOM)"), s.cla_h0, "1/rad"),
            (
                "downwash d(eps)/d(alpha)" + (" (given)" if cfg.deda_given is not None else " (elliptic wing)"),
                s.deda,
                "",
            ),
            (f"tail CL_alpha x (1 - d(eps)/d(alpha)) x eta_h ({cfg.eta_h:g})", s.cla_h, "1/rad"),
            ("airplane CL_alpha = CL_a,w + CL_a,h S_h/S", s.cla, "1/rad"),
        ]
        if s.kf is not None:
            slopes.append((f"Gilruth K_f at p = {s.p_fuselage:.3f}", s.kf, ""))
        parts = [(f"{k} Cm_alpha", v, "1/rad") for k, v in s.cm_alpha_parts.items()]
        parts += [(f"{k} dCm/dCL", v / s.cla, "") for k, v in s.cm_alpha_parts.items()]
        result = [
            _station(u, "c.g. station", cfg.x_cg),
            ("Cm_alpha (pitch stiffness)", s.cm_alpha, "1/rad"),
            ("dCm/dCL, whole-airplane CL", s.dcm_dcl, ""),
            ("dCm/dCL_w, Kroo's wing-CL approximation", s.kroo_dcm_dcl, ""),
            _station(u, "neutral point (exact)", s.neutral_point),
            ("neutral point, fraction of MAC from its leading edge", (s.neutral_point - cfg.x_le) / cfg.c, ""),
            _station(u, "neutral point (Kroo approximation)", s.kroo_neutral_point),
            ("... as a fraction of MAC", (s.kroo_neutral_point - cfg.x_le) / cfg.c, ""),
            ("static margin (exact)", s.static_margin, "c"),
            ("static margin (Kroo approximation)", s.kroo_static_margin, "c"),
            ("tail volume S_h l_h / (S c), arm from the c.g.", s.tail_volume, ""),
        ]
        out += [("lift slopes", slopes), ("contributions", parts), ("geometry build-up", result)]
    margin = r.derivatives["static_margin"] if r.derivatives else s.static_margin
    note = "" if TYPICAL_MARGIN[0] <= margin <= TYPICAL_MARGIN[1] else " (outside the typical 5-40 %)"
    whose = "the derivatives'" if r.derivatives else "the geometry's"
    out.append(("verdict", [(f"static margin ({whose})", f"{r.verdict}{note}", "")]))
    return out


def static_dict(r) -> dict:
    s, cfg = r.static, r.config
    out = {"file": r.file, "name": r.name}
    if s is not None:
        out |= {
            "mach": s.mach,
            "mach_source": r.mach_source,
            "cl_alpha_wing": s.cla_w,
            "cl_alpha_tail_isolated": s.cla_h0,
            "downwash_gradient": s.deda,
            "cl_alpha_tail": s.cla_h,
            "cl_alpha": s.cla,
            "kf": s.kf,
            "fuselage_position": s.p_fuselage,
            "contributions": {k: {"cm_alpha": v, "dcm_dcl": v / s.cla} for k, v in s.cm_alpha_parts.items()},
            "cg": cfg.x_cg,
            "cm_alpha": s.cm_alpha,
            "dcm_dcl": s.dcm_dcl,
            "neutral_point": s.neutral_point,
            "neutral_point_mac": (s.neutral_point - cfg.x_le) / cfg.c,
            "static_margin": s.static_margin,
            "tail_volume": s.tail_volume,
            "kroo": {
                "dcm_dcl": s.kroo_dcm_dcl,
                "neutral_point": s.kroo_neutral_point,
                "neutral_point_mac": (s.kroo_neutral_point - cfg.x_le) / cfg.c,
                "static_margin": s.kroo_static_margin,
            },
        }
    out["verdict"] = r.verdict
    if r.derivatives is not None:
        out["derivatives"] = r.derivatives
        out["modes_use"] = "derivatives"
        out["margin_disagreement"] = r.disagreement
    return out


def trim_sections(r) -> list:
    t, u, deg = r.trim, r.units, math.degrees
    rows = [
        (f"CL to trim ({r.cl_source})", t.CL, ""),
        ("trimmed by", r.control, ""),
        ("wing alpha from its zero-lift line", deg(t.alpha), "deg"),
        ("body alpha (fuselage ref. line)", deg(t.alpha_body), "deg"),
        ("tail incidence (to fuselage ref. line)", deg(t.tail_incidence), "deg"),
    ]
    if t.elevator is not None:
        rows.append(("elevator", deg(t.elevator), "deg"))
    from .model.spec import FORCE

    force, k = FORCE.symbol(u), 1 / FORCE.factor(u)
    rows += [
        ("wing CL", t.CL_w, ""),
        ("tail CL (local)", t.CL_h, ""),
        ("wing lift", t.lift_wing * k, force),
        ("tail lift (negative: download)", t.lift_tail * k, force),
        ("Cm at the trim point (recomputed)", t.Cm, ""),
    ]
    s = r.static.static
    cg = [
        _station(u, "c.g. station", r.static.config.x_cg),
        ("static margin", s.static_margin, "c"),
        _station(u, "neutral point", s.neutral_point),
    ]
    if r.cg_for_margin is not None:
        label = f"c.g. for a static margin of {r.cg_for_margin[0]:g} (trimmed there)"
        cg.append(_station(u, label, r.cg_for_margin[1]))
    rng = r.cg_range
    cg.append(_station(u, f"aft c.g. limit (static margin {rng['min_static_margin']:g})", rng["aft"]))
    fwd = rng["forward"]
    label = f"forward c.g. limit (trim at CL {rng['at_CL']:.3g})"
    cg.append(_station(u, label, fwd) if fwd is not None else (label, "no control limit given", ""))
    return [("trim", rows), ("c.g.", cg)]


def trim_dict(r) -> dict:
    t = r.trim
    return {
        "file": r.file,
        "name": r.name,
        "control": r.control,
        "CL": t.CL,
        "alpha": t.alpha,
        "alpha_body": t.alpha_body,
        "tail_incidence": t.tail_incidence,
        "elevator": t.elevator,
        "CL_wing": t.CL_w,
        "CL_tail": t.CL_h,
        "lift_wing": t.lift_wing,
        "lift_tail": t.lift_tail,
        "Cm": t.Cm,
        "cg": r.static.config.x_cg,
        "neutral_point": r.static.static.neutral_point,
        "static_margin": r.static.static.static_margin,
        "cg_for_static_margin": None
        if r.cg_for_margin is None
        else {"static_margin": r.cg_for_margin[0], "cg": r.cg_for_margin[1]},
        "cg_range": r.cg_range,
    }


SCALE_ROWS = (
    ("span", "length"), ("area", "area"), ("chord", "length"), ("mass", "mass"), ("weight", "force"),
    ("Ixx", "inertia"), ("Iyy", "inertia"), ("Izz", "inertia"), ("Ixz", "inertia"), ("speed", "speed"),
    ("altitude", "length"), ("density", "density"), ("mach", "none"), ("wing_loading", "pressure"),
    ("time_scale", "time"),
)  # fmt: skip


def scale_sections(r) -> list:
    from .model import spec

    units = {
        "length": spec.LENGTH,
        "area": spec.AREA,
        "mass": spec.MASS,
        "force": spec.FORCE,
        "inertia": spec.INERTIA,
        "speed": spec.SPEED,
        "density": spec.DENSITY,
        "pressure": spec.Unit("Pa", "lbf/ft^2", 1, -2),
        "time": spec.Unit("s", "s"),
        "none": spec.NONE,
    }
    rows = []
    for key, kind in SCALE_ROWS:
        if key not in r.full:
            continue
        unit = units[kind]
        f = 1 / unit.factor(r.units)
        symbol = unit.symbol(r.units).strip("-")
        rows.append((f"{key}: airplane -> model", f"{num(r.full[key] * f)} -> {num(r.model[key] * f)}", symbol))
    k = r.factors
    factors = [
        ("length x", k.length, ""),
        ("mass x (lambda^3 sigma)", k.mass, ""),
        ("inertia x (lambda^5 sigma)", k.inertia, ""),
        ("speed x (sqrt lambda)", k.speed, ""),
        ("time x (sqrt lambda)", k.time, ""),
        ("wing loading x (lambda sigma)", k.wing_loading, ""),
        ("density ratio sigma", k.density, ""),
    ]
    return [("dynamically similar model (Froude scaling, same mu, i and CL)", rows), ("factors", factors)]


def scale_dict(r) -> dict:
    return {
        "file": r.file,
        "name": r.name,
        "factor": r.factors.length,
        "factors": r.factors._asdict(),
        "altitude_model": r.altitude_model,
        "full": r.full,
        "model": r.model,
    }


def dimensionless_section(d) -> tuple:
    return (
        "dimensionless mass (Kroo 3.3.3: mu = 2m/(rho S c), t* = c/2V)",
        [
            ("mu", d.mu, ""),
            ("i_xx", d.i_xx, ""),
            ("i_yy", d.i_yy, ""),
            ("i_zz", d.i_zz, ""),
            ("time scale c/(2V)", d.time_scale, "s"),
        ],
    )


def _cell(value) -> str:
    return value if isinstance(value, str) else num(value)


def sections_tables(title: str, sections: list) -> list:
    from rich.markup import escape

    t = _table(escape(title), show_header=False)
    t.add_column("quantity")
    t.add_column("value", justify="right", no_wrap=True)
    t.add_column("unit", no_wrap=True)
    for k, (name, rows) in enumerate(sections):
        if k:
            t.add_section()
        t.add_row(f"[bold]{escape(name)}[/bold]")
        for label, value, unit in rows:
            t.add_row(escape(label), _cell(value), escape(unit))
    return [t]


def sections_markdown(title: str, sections: list) -> str:
    out = [f"### {title}", ""]
    for name, rows in sections:
        out += [f"**{name}**", "", "| quantity | value | unit |", "|---|---|---|"]
        out += ["| " + label.replace("|", "\\|") + f" | {_cell(value)} | {unit} |" for label, value, unit in rows]
        out.append("")
    return "\n".join(out)


def plain(x):
    """A value as JSON holds it: numpy scalars and arrays as Python numbers and lists, tuples as lists, and NaN or
    an infinity as None (JSON has no NaN: `null` where a figure does not exist)."""
    if isinstance(x, dict):
        return {str(k): plain(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [plain(v) for v in x]
    if hasattr(x, "tolist"):  # numpy scalar or array
        return plain(x.tolist())
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def to_json(docs: list[dict], array: bool = False) -> str:
    """One file's document as an object, several as an array; ``array``: always an array (--json-array)."""
    import json

    return json.dumps(plain(docs if array or len(docs) != 1 else docs[0]), indent=2, allow_nan=False)


def csv_cell(x) -> str:
    """A value as a CSV cell: numbers in full (shortest round-trip) precision, none (or NaN) empty, true/false."""
    if x is None:
        return ""
    if isinstance(x, str):
        return x
    if hasattr(x, "item"):  # a numpy scalar
        x = x.item()
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    return repr(x) if math.isfinite(x) else ""


# SI unit of each number of the static, trim and scale JSON documents, by its key (the last part of its path);
# "" for a dimensionless number. Their CSV (`-f csv`) is the JSON flattened: file, key, value, unit.
JSON_UNITS = {
    # static
    "mach": "", "cl_alpha_wing": "1/rad", "cl_alpha_tail_isolated": "1/rad", "downwash_gradient": "",
    "cl_alpha_tail": "1/rad", "cl_alpha": "1/rad", "kf": "", "fuselage_position": "", "cm_alpha": "1/rad",
    "dcm_dcl": "", "cg": "m", "neutral_point": "m", "neutral_point_mac": "", "static_margin": "",
    "tail_volume": "", "verdict": "", "mach_source": "", "cn_alpha": "1/rad", "modes_use": "",
    "margin_disagreement": "",
    # trim
    "control": "", "CL": "", "alpha": "rad", "alpha_body": "rad", "tail_incidence": "rad", "elevator": "rad",
    "CL_wing": "", "CL_tail": "", "lift_wing": "N", "lift_tail": "N", "Cm": "", "forward": "m", "aft": "m",
    "min_static_margin": "", "at_CL": "", "cg_for_static_margin": "",
    # scale (the `factors` are ratios)
    "factor": "", "altitude_model": "m", "span": "m", "area": "m^2", "chord": "m", "mass": "kg", "weight": "N",
    "Ixx": "kg m^2", "Iyy": "kg m^2", "Izz": "kg m^2", "Ixz": "kg m^2", "speed": "m/s", "altitude": "m",
    "density": "kg/m^3", "wing_loading": "Pa", "time_scale": "s",
    # --dimensionless
    "mu": "", "i_xx": "", "i_yy": "", "i_zz": "",
}  # fmt: skip


def flat(doc: dict, prefix: str = "") -> list[tuple[str, object]]:
    """(dotted key, value) of every leaf of a JSON document; list items as key[i]."""
    out = []
    for k, v in doc.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out += flat(v, key + ".")
        elif isinstance(v, list | tuple):
            for i, x in enumerate(v):
                out += flat(x, f"{key}[{i}].") if isinstance(x, dict) else [(f"{key}[{i}]", x)]
        else:
            out.append((key, v))
    return out


def json_unit(key: str) -> str:
    """The SI unit of a flattened key of a static, trim or scale document (JSON_UNITS)."""
    if key.startswith("factors."):
        return ""
    return JSON_UNITS.get(key.rsplit(".", 1)[-1].split("[")[0], "")


def docs_csv(docs: list[dict]) -> str:
    """Key-value JSON documents (static, trim, scale) as one CSV: file, key (the JSON path), value (SI, as the
    JSON), unit."""
    import csv

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["file", "key", "value", "unit"])
    for doc in docs:
        for key, value in flat({k: v for k, v in doc.items() if k not in ("file", "name")}):
            w.writerow([doc["file"], key, csv_cell(value), json_unit(key)])
    return buf.getvalue()


# --- stabcli check ----------------------------------------------------------------------------------------------
CHECK_COLUMNS = ("file", "item", "expected", "got", "difference", "tolerance", "unit", "result")
MODE_UNITS = {"eigenvalue": "1/s", "omega_n": "rad/s", "period": "s", "time_to_half": "s", "time_to_double": "s",
              "time_constant": "s"}  # fmt: skip
CHECK_TABLE_COLUMNS = ("item", "expected", "got", "diff.", "tol.", "result")


def _check_value(x) -> str:
    if isinstance(x, list | tuple):
        return eigenvalue(complex(*x), compact=True)
    if isinstance(x, str):
        return x
    if x is None or isinstance(x, bool):
        return {True: "true", False: "false", None: DASH}[x]
    return str(x) if isinstance(x, int) else num(x)


def unchecked(r) -> bool:
    """A row that says a file has no `expect:` block (checking.check)."""
    return r.item == "expect" and r.expected is None and r.got is None


def check_unit(item: str) -> str:
    """The SI unit of a checked item's values, e.g. modes.short_period.omega_n -> rad/s."""
    section, _, rest = item.partition(".")
    field = rest.rsplit(".", 1)[-1]
    return MODE_UNITS.get(field, "") if section == "modes" else JSON_UNITS.get(field, "")


def check_cells(r) -> list[str]:
    result = "unchecked" if unchecked(r) and r.ok else "pass" if r.ok else "FAIL"
    result += f": {r.message}" if r.message else ""
    return [r.file, r.item, _check_value(r.expected), _check_value(r.got), _check_value(r.difference),
            _check_value(r.tolerance), check_unit(r.item), result]  # fmt: skip


def check_summary(rows) -> str:
    """The closing line, in the plain form CI log readers recognise."""
    failed = sum(not r.ok for r in rows)
    skipped = sum(r.ok and unchecked(r) for r in rows)
    return f"{len(rows) - failed - skipped} passed, {failed} failed" + (
        f", {skipped} unchecked" if skipped else ""
    )


def check_table(rows) -> list:
    """A table per file, titled with it (a long path then never widens the columns); the item column drops the
    `modes.` prefix and says what was compared."""
    from rich.markup import escape

    tables = []
    for file in dict.fromkeys(r.file for r in rows):
        t = _table(f"[bold]{escape(file)}[/bold]")
        for col in CHECK_TABLE_COLUMNS:
            t.add_column(col, justify="left" if col in ("item", "result") else "right", no_wrap=col != "result")
        for r in (r for r in rows if r.file == file):
            _, item, expected, got, _, _, _, result = check_cells(r)
            short = [num(x, 2) if isinstance(x, float) else DASH for x in (r.difference, r.tolerance)]
            cells = (item.removeprefix("modes."), expected, got, *short, result)
            t.add_row(*(escape(c) for c in cells), style=None if r.ok else "bold red")
        tables.append(t)
    return tables


def check_json(rows) -> str:
    keys = ("file", "item", "expected", "got", "difference", "tolerance", "ok", "message")
    import json

    return json.dumps(plain([{k: getattr(r, k) for k in keys} for r in rows]), indent=2, allow_nan=False)


def check_markdown(rows) -> str:
    out = ["| " + " | ".join(CHECK_COLUMNS) + " |", "|" + "---|" * len(CHECK_COLUMNS)]
    out += ["| " + " | ".join(check_cells(r)) + " |" for r in rows]
    return "\n".join([*out, "", check_summary(rows)])


def check_csv(rows) -> str:
    import csv

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CHECK_COLUMNS)
    w.writerows(check_cells(r) for r in rows)
    return buf.getvalue()


def junit_xml(rows) -> str:
    """JUnit XML: one test suite per file, one test case per checked value."""
    import xml.etree.ElementTree as ET

    suites = ET.Element("testsuites", name="stabcli check")
    for file in dict.fromkeys(r.file for r in rows):
        mine = [r for r in rows if r.file == file]
        suite = ET.SubElement(suites, "testsuite", name=file, tests=str(len(mine)),
                              failures=str(sum(not r.ok for r in mine)),
                              skipped=str(sum(r.ok and unchecked(r) for r in mine)))  # fmt: skip
        for r in mine:
            case = ET.SubElement(suite, "testcase", classname=file, name=r.item)
            if r.ok and unchecked(r):  # CI shows it as skipped; --strict makes it a failure
                ET.SubElement(case, "skipped", message=r.message)
            elif not r.ok:
                cells = check_cells(r)
                failure = ET.SubElement(case, "failure", message=r.message or "outside the tolerance")
                failure.text = f"expected {cells[2]}, got {cells[3]}, difference {cells[4]}, tolerance {cells[5]}"
    return ET.tostring(suites, encoding="unicode", xml_declaration=True) + "\n"


# --- sweeps ------------------------------------------------------------------------------------------------------
SWEEP_EXTRA = {  # chunk field -> (column, unit) of the sweep CSV beyond the modes
    "static_margin": "static_margin [c]", "neutral_point": "neutral_point [m]",
    "static_margin_geometry": "static_margin_geometry [c]", "neutral_point_geometry": "neutral_point_geometry [m]",
    "CL": "CL", "CD": "CD", "alpha_body": "alpha_body [rad]", "elevator": "elevator [rad]",
    "elevator_change": "elevator_change [rad]",
}  # fmt: skip
SWEEP_MODE_UNITS = {"eigenvalue_real": "1/s", "eigenvalue_imag": "1/s", "omega_n": "rad/s", "period": "s",
                    "time_to_half": "s", "time_to_double": "s", "time_constant": "s"}  # fmt: skip


def _swept_unit(ac, name: str):
    """The model.spec Unit of a swept quantity (that of the file's field it replaces)."""
    from . import sweeping
    from .model import spec as S

    spec = sweeping._spec(ac, name) or S.spec_at({"altitude": ("flight", "altitude"),
                                                  "cg": ("geometry", "cg")}.get(name, ()))  # fmt: skip
    return spec.unit if isinstance(spec, S.Num) else S.NONE


def sweep_value_unit(ac, name: str) -> tuple[float, str]:
    """(factor from SI, unit) of a swept value as the sweep shows it: SI, except angles named `_deg` (degrees)
    and slopes named `_per_deg` (per degree), whose names say so."""
    from . import sweeping
    from .model import spec as S

    if name.endswith("_deg") or name.endswith("_per_deg"):
        return 1 / sweeping.sweep_unit(ac, name), "deg" if name.endswith("_deg") else "1/deg"
    unit = _swept_unit(ac, name)
    return 1.0, "" if unit is S.NONE else unit.si


def sweep_file_unit(ac, name: str) -> tuple[float, str]:
    """(factor from SI, unit) of a swept value in the file's own units, as the user typed it after --vary."""
    from . import sweeping
    from .model import spec as S

    k = 1 / sweeping.sweep_unit(ac, name)
    if name.endswith("_deg") or name.endswith("_per_deg"):
        return k, "deg" if name.endswith("_deg") else "1/deg"
    unit = _swept_unit(ac, name)
    return k, "" if unit is S.NONE else unit.symbol(ac.units)


def _clean(x: float) -> float:
    """A grid value without the float noise of its unit conversion (42.672000000000004 -> 42.672)."""
    return float(f"{x:.12g}")


def sweep_points(ac, chunk):
    """(index in chunk, {name: value}, [mode dicts], static dict, trim dict) for every point of a SweepChunk; each
    mode dict has the fields of the modes JSON. Conjugate pairs appear once (imag >= 0). Values as
    ``sweep_value_unit`` shows them."""
    from .core.modes import characteristics

    n = next(iter(chunk.values.values())).size
    factors = {k: sweep_value_unit(ac, k)[0] for k in chunk.values}
    for i in range(n):
        point = {k: _clean(float(v[i]) * factors[k]) for k, v in chunk.values.items()}
        modes = []
        for motion, _, w, names in chunk.systems:
            for lam, name in zip(w[i], names[i], strict=True):
                lam = complex(lam)
                if lam.imag < 0:
                    continue
                c = characteristics(lam)
                modes.append({"name": name, "motion": motion, "eigenvalue": [lam.real, lam.imag], **c})
        static = {k: float(v[i]) for k, v in chunk.static.items()} if chunk.static else {}
        trim = {k: float(v[i]) for k, v in chunk.trim.items()} if chunk.trim else {}
        yield i, point, modes, static, trim


def sweep_header(ac, names: list[str], chunk) -> list[str]:
    """The sweep table's columns, each with its unit (SI, as JSON; `_deg` names in degrees)."""
    varied = [f"{n} [{u}]" if (u := sweep_value_unit(ac, n)[1]) else n for n in names]
    modes = [f"{c} [{SWEEP_MODE_UNITS[c]}]" if c in SWEEP_MODE_UNITS else c for c in CSV_MODE_COLUMNS]
    return varied + modes + [SWEEP_EXTRA[k] for k in (*(chunk.static or {}), *(chunk.trim or {}))]


def sweep_columns(ac, chunk) -> tuple[list, list[str]]:
    """A SweepChunk as table columns, one row per mode of each point (as ``sweep_points``), in the order of
    ``sweep_header``: each column an (R,) float array, an (R,) integer array of indices into the labels
    returned beside them (mode, motion, stable), or a csvtext.PerPoint column of the point's values; and each
    row's point."""
    import numpy as np

    from .csvtext import PerPoint

    w = np.concatenate([s[2] for s in chunk.systems], axis=1)
    names = np.concatenate([s[3] for s in chunk.systems], axis=1)
    motion = np.concatenate([np.full(s[2].shape, k) for k, s in enumerate(chunk.systems)], axis=1)
    rows, cols = np.nonzero(w.imag >= 0)  # one row per mode: conjugate pairs once; grouped by point
    lam = w[rows, cols]
    re, im = lam.real, lam.imag
    omega = np.abs(lam)
    nan = np.full(re.shape, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.log(2.0) / np.abs(re)
        figures = [re, im, omega, np.where(omega > 0, -re / omega, nan), np.where(im > 0, 2 * np.pi / im, nan),
                   np.where(re < 0, t, nan), np.where(re > 0, t, nan),
                   np.where((im == 0) & (re != 0), 1 / np.abs(re), nan)]  # fmt: skip
    table, codes = np.unique(names[rows, cols].astype(str), return_inverse=True)
    labels = [*table, *(s[0] for s in chunk.systems), "false", "true"]
    m, n = len(table), w.shape[0]
    head = [PerPoint(np.asarray(v, dtype=float) * sweep_value_unit(ac, k)[0]) for k, v in chunk.values.items()]
    per_point = (*(chunk.static or {}).values(), *(chunk.trim or {}).values())
    tail = [PerPoint(np.broadcast_to(np.asarray(v, dtype=float), n)) for v in per_point]
    stable = m + len(chunk.systems) + (re < 0)
    return [*head, codes, m + motion[rows, cols], *figures, stable, *tail], labels, rows


def sweep_csv(ac, names: list[str], chunks):
    """The sweep's CSV text, piece by piece: the header, then each chunk's lines, written by ``csvtext`` (10
    significant digits; compiled for large chunks). A chunk's text is made in a second thread while the next
    chunk is solved (the compiled writer and the eigen-solver both leave Python's lock), so on two cores the
    output costs little beyond the analysis."""
    from concurrent.futures import ThreadPoolExecutor

    from . import csvtext

    def text(chunk):
        columns, labels, point_of = sweep_columns(ac, chunk)
        return csvtext.csv(columns, labels, point_of)

    pending = None
    with ThreadPoolExecutor(1) as writer:
        for chunk in chunks:
            if pending is None:
                yield ",".join(sweep_header(ac, names, chunk)) + "\n"
            done, pending = pending, writer.submit(text, chunk)
            if done is not None:
                yield done.result()
        if pending is not None:
            yield pending.result()


def sweep_parquet(ac, names: list[str], chunks, path: str) -> int:
    """Write the sweep to a Parquet file (the `parquet` extra: pyarrow, imported only here), the columns of the
    CSV with mode, motion and stable as dictionary-encoded text and booleans; chunk by chunk into a temporary
    file renamed into place at the end, so nothing half-written is left. Returns the number of rows."""
    import os
    import tempfile

    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    from .csvtext import PerPoint

    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".stabcli-", suffix=".parquet")
    os.close(fd)
    rows, writer = 0, None
    try:
        for chunk in chunks:
            header = sweep_header(ac, names, chunk)
            columns, labels, point_of = sweep_columns(ac, chunk)
            arrays = []
            for name, col in zip(header, columns, strict=True):
                if isinstance(col, PerPoint):
                    arrays.append(pa.array(col.values[point_of]))
                elif col.dtype.kind == "f":
                    arrays.append(pa.array(col, mask=np.isnan(col)))
                elif name == "stable":
                    arrays.append(pa.array(np.asarray(labels)[col] == "true"))
                else:
                    arrays.append(pa.DictionaryArray.from_arrays(pa.array(col, pa.int32()), pa.array(labels)))
            batch = pa.table(arrays, names=header)
            if writer is None:
                writer = pq.ParquetWriter(tmp, batch.schema)
            writer.write_table(batch)
            rows += batch.num_rows
        if writer is not None:
            writer.close()
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return rows


def sweep_json(points) -> list[dict]:
    """The sweep as a list of points: the varied values under `point` (SI; `_deg` names in degrees), `modes` as
    in `stabcli modes --format json`, the static margins and neutral points (`static_margin` is that of the
    derivatives the modes use; `static_margin_geometry` the geometry build-up's beside it), `trim` (CL, CD,
    alpha_body) where the condition was re-trimmed, and `changes`: how the modes differ from the previous
    point's (a pair that split into real roots, a change of character)."""
    docs = []
    for k, (p, m, s, t) in enumerate(points):
        changes = sweep_events([(points[k - 1][0], points[k - 1][1]), (p, m)]) if k else []
        docs.append({"point": p, "modes": m, **s, **({"trim": t} if t else {}), "changes": changes})
    return docs


def sweep_events(points: list[tuple[dict, list[dict]]]) -> list[str]:
    """Where the set of mode names changes between consecutive points: a pair that splits into real roots, two
    modes that exchange character, a mode that appears."""
    events = []
    for (p0, m0), (p1, m1) in itertools.pairwise(points):
        a, b = {m["name"] for m in m0}, {m["name"] for m in m1}
        if a != b:
            where = ", ".join(f"{k} {num(p0[k])} -> {num(p1[k])}" for k in p0 if p0[k] != p1[k])
            events.append(f"{where}: {', '.join(sorted(a - b))} became {', '.join(sorted(b - a))}")
    return events


def _margins_disagree(points) -> list[str]:
    """Lines naming the points where the derivatives' and the geometry's static margins differ beyond the
    threshold (sweeping.MARGIN_DISAGREEMENT)."""
    from .analysis import MARGIN_DISAGREEMENT

    bad = [(p, s) for p, _, s, _ in points if "static_margin_geometry" in s
           and abs(s["static_margin"] - s["static_margin_geometry"]) > MARGIN_DISAGREEMENT]  # fmt: skip
    if not bad:
        return []
    p, s = bad[0]
    where = ", ".join(f"{k} {num(v)}" for k, v in p.items())
    return [f"the derivatives' static margin ({num(s['static_margin'])}) and the geometry's "
            f"({num(s['static_margin_geometry'])}) differ by more than {MARGIN_DISAGREEMENT:g} c at {len(bad)} of "
            f"{len(points)} points (first: {where}); the modes go with the derivatives'"]  # fmt: skip


def _varied(ac, points) -> tuple[list[str], dict]:
    """Column heads of the swept values in the file's units, and each name's factor from the points' values."""
    heads, factors = [], {}
    for name in points[0][0] if points else []:
        k, unit = sweep_file_unit(ac, name)
        factors[name] = k / sweep_value_unit(ac, name)[0]
        heads.append(f"{name} [{unit}]" if unit else name)
    return heads, factors


def sweep_markdown(ac, points: list, notes: list[str] = ()) -> str:
    varied, factors = _varied(ac, points)
    cols = [*varied, "mode", "eigenvalue [1/s]", "omega_n [rad/s]", "zeta", "static margin [c]"]
    out = [f"### {ac.name} (`{ac.file}`)", "", "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for point, modes, st, _ in points:
        for m in modes:
            cells = [*(num(v * factors[k]) for k, v in point.items()), m["name"],
                     eigenvalue(complex(*m["eigenvalue"])), num(m["omega_n"]), num(m["zeta"]),
                     num(st.get("static_margin"))]  # fmt: skip
            out.append("| " + " | ".join(cells) + " |")
    out += [""] + [f"- {n}" for n in (*notes, *_margins_disagree(points))]
    return "\n".join(out)


def sweep_table(ac, points: list, events: list[str], notes: list[str] = (), limit: int = 400) -> list:
    from rich.markup import escape

    out = []
    varied, factors = _varied(ac, points)
    static = points[0][2] if points else {}
    trimmed = bool(points and points[0][3])
    margins = [k for k in ("static_margin", "static_margin_geometry") if k in static]
    heads = {"static_margin": "SM", "static_margin_geometry": "SM geom."}
    units = [h for h in varied if "[" in h]
    units += ["eigenvalue [1/s]", "ω_n [rad/s]", "t_½ or 2× [s]"]
    if margins:
        units.append("SM: static margin [c] of the derivatives the modes use" +
                     ("; SM geom.: of the geometry build-up" if len(margins) == 2 else ""))  # fmt: skip
    if trimmed:
        units.append("CL: the lift coefficient that trims the point")
    t = _table(f"{escape(ac.name)}  [dim]{escape(ac.file)}[/dim]", caption=escape("; ".join(units)),
               caption_justify="left")  # fmt: skip
    cols = [*(h.split(" [")[0] for h in varied), *(["CL"] if trimmed else []), "mode", "eigenvalue", "ω_n", "ζ",
            "t_½ or 2×", *(heads[k] for k in margins)]  # fmt: skip
    for col in cols:
        t.add_column(escape(col), justify="left" if col in ("mode", "eigenvalue") else "right", no_wrap=True)
    rows = 0
    for k, (point, modes, st, trim) in enumerate(points):
        if k:
            t.add_section()
        for j, m in enumerate(modes):
            rows += 1
            if rows > limit:
                break
            lam = complex(*m["eigenvalue"])
            half = half_or_double(m["time_to_half"], m["time_to_double"])
            lead = [num(v * factors[name]) if j == 0 else "" for name, v in point.items()]
            cl = [num(trim["CL"]) if j == 0 else ""] if trimmed else []
            sm = [num(st[key]) if j == 0 else "" for key in margins]
            t.add_row(*lead, *cl, m["name"], eigenvalue(lam, compact=True), num(m["omega_n"]), num(m["zeta"]),
                      half, *sm, style="bold red" if lam.real > 0 else None)  # fmt: skip
    out.append(t)
    if rows > limit:
        out.append(f"... {rows - limit} more rows: use --format csv for the whole sweep")
    if events:
        out.append("changes along the sweep:\n" + "\n".join(f"  {e}" for e in events))
    lines = [*notes, *_margins_disagree(points)]
    if lines:
        out.append("\n".join(f"note: {escape(n)}" for n in lines))
    return out


def approximation_dict(a) -> dict:
    pair = lambda z: None if z is None else [z.real, z.imag]  # noqa: E731
    return {"mode": a.mode, "method": a.method, "approximate": pair(a.approximate), "exact": pair(a.exact),
            "figure": a.figure, "approximate_value": a.approx_value, "exact_value": a.exact_value,
            "error": a.error, "note": a.note, "period_error": a.period_error,
            "damping_error": a.damping_error}  # fmt: skip


def approximations_table(approx: list):
    from rich.markup import escape

    t = _table("classical approximations beside the exact roots")
    for col in ("mode", "approximation", "approximate", "exact", "error", "note"):
        t.add_column(
            col, justify="right" if col == "error" else "left", no_wrap=col not in ("note", "approximation")
        )
    for a in approx:
        if a.figure == "period":
            got, want = f"T {num(a.approx_value)} s", f"T {num(a.exact_value)} s"
        else:
            got = eigenvalue(a.approximate, compact=True)
            want = eigenvalue(a.exact, compact=True)
        err = DASH if a.error is None else f"{100 * a.error:.1f} %"
        t.add_row(a.mode, escape(a.method), got, want, err, escape(a.note))
    return t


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
    from .importers import yaml_number
    from .sources import CONTROL_KEYS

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
