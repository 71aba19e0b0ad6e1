"""AVL's own example files (tests/data/avl-runs: the runs/ folder of the AVL distribution), read as AVL reads them.

Each is imported (`stabcli import avl`, with its .mass and .run where they exist) and its lattice analysed at
alpha = 3 deg at the file's own Mach number and moment reference (Xref), against AVL 3.52 itself (OptVL) run on the
original file (``optvl_run.avl_file_derivatives``). Expected: AVL's numbers, computed in the test; tolerance the
issue's 1 % (0.002 absolute for small ones); measured 1e-8 where stabcli models everything in the file.

What stabcli does not model is said, not silently dropped: BODY (AVL's slender-body source and doublet lines) in
bd, bd2, sub, supra, supraf (supraf has no surface at all and is refused); NOALBE and NOLOAD surfaces in d81t and
ttest (refused at their line); CDCL section polars in testcd (read, no viscous drag or moments). Files with
iYsym = 1 (AVL's image about y = 0) become full-span (`y_duplicate`); AVL's image gives the symmetric flow only, so
for them only the longitudinal derivatives are compared.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from conftest import run

from stabcli.core import vlm
from stabcli.importers.avl_geometry import parse_avl
from stabcli.model.aircraft import load_aircraft

RUNS = Path(__file__).resolve().parents[1] / "data" / "avl-runs"
FILES = sorted(p.stem for p in RUNS.glob("*.avl"))
REFUSED = {"d81t": "NOALBE", "ttest": "NOALBE", "supraf": "no SURFACE"}
NOT_MODELLED = {"bd": "BODY", "bd2": "BODY", "sub": "BODY", "supra": "BODY", "testcd": "CDCL"}
LONGITUDINAL = ("CL", "CL_alpha", "Cm_alpha", "CL_q", "Cm_q")
LATERAL = ("CY_beta", "Cl_beta", "Cn_beta", "CY_p", "Cl_p", "Cn_p", "CY_r", "Cl_r", "Cn_r")


def imported(name: str, tmp_path: Path):
    args = ["import", "avl", str(RUNS / f"{name}.avl"), "-o", str(tmp_path / f"{name}.yaml")]
    for kind in ("mass", "run"):
        if (RUNS / f"{name}.{kind}").exists():
            args += [f"--{kind}", str(RUNS / f"{name}.{kind}")]
    return run(*args)


def test_the_folder_is_all_there():
    assert len(FILES) == 30


@pytest.mark.parametrize("name", FILES)
def test_every_avl_example_imports_or_is_refused_for_what_stabcli_cannot_model(name, tmp_path):
    r = imported(name, tmp_path)
    if name in REFUSED:
        assert r.exit_code == 2 and REFUSED[name] in r.stderr and r.stdout == "", r.stderr
        return
    assert r.exit_code == 0, r.stderr
    ac = load_aircraft(str(tmp_path / f"{name}.yaml"))  # what the import writes, its own loader reads
    assert ac.lattice is not None
    if NOT_MODELLED.get(name) == "BODY":
        assert "BODY" in (tmp_path / f"{name}.yaml").read_text(encoding="utf-8")  # said, in the file


@pytest.mark.parametrize("name", [n for n in FILES if n not in REFUSED and n not in NOT_MODELLED])
def test_every_avl_example_gives_avls_derivatives(avl, name, tmp_path):
    """The imported file's lattice against AVL on the original file: every main derivative within 1 % (0.002)."""
    r = imported(name, tmp_path)
    assert r.exit_code == 0, r.stderr
    ac = load_aircraft(str(tmp_path / f"{name}.yaml"))
    head = parse_avl((RUNS / f"{name}.avl").read_text(encoding="utf-8", errors="replace"), name, str(RUNS))
    lm = ac.lattice
    L = math.sqrt(ac.reference.area / head["sref"])  # the .mass file's length unit [m], 1 without one
    ref = lm.reference._replace(point=tuple(L * v for v in head["ref"]))
    alpha = math.radians(3.0)
    ours = vlm.scalar(vlm.analyse(vlm.build_lattice(lm.surfaces), ref, mach=head["mach"], alpha=alpha,
                                  cd0=lm.cd0, options=lm.options)).coefficients  # fmt: skip
    theirs = avl.avl_file_derivatives(RUNS / f"{name}.avl", alpha)
    keys = LONGITUDINAL + (() if head["iysym"] == 1 else LATERAL)
    bad = {k: (ours[k], theirs[k]) for k in keys if abs(ours[k] - theirs[k]) > max(0.01 * abs(theirs[k]), 0.002)}
    assert not bad, bad
