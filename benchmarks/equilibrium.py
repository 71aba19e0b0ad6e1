"""A lattice airplane's condition sweep against fresh lattice analyses, side by side in one run (issue 15).

Goal: a 1,000-point speed sweep of a ~500-vortex lattice airplane (tests/data/trainer-lattice.yaml: 456
vortices, the trainer AVL geometry) costs under 1/20 of 1,000 fresh lattice analyses. The sweep factorises the
lattice at a few Chebyshev nodes in Mach and trims every point as new right-hand sides (stabcli.equilibrium); a
fresh analysis builds, factorises and trims the lattice at the point's Mach number (what re-running AVL or
stabcli on the file written at that speed costs). The fresh analyses are timed on --fresh of the points and
scaled to 1,000 (they are independent: the cost is linear in their number).

    python benchmarks/equilibrium.py [--points 1000] [--fresh 20]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stabcli import equilibrium, load_aircraft, sources  # noqa: E402
from stabcli.core import vlm  # noqa: E402
from stabcli.sweeping import sweep, sweep_grid  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--fresh", type=int, default=20)
    args = ap.parse_args()
    ac = sources.resolve(load_aircraft(str(ROOT / "tests/data/trainer-lattice.yaml")))
    surfaces, ref, cd0, options, _ = sources.lattice_model(ac)
    V = np.linspace(8.0, 16.0, args.points)
    rho = ac.flight.density
    mach = equilibrium.mach_number(ac, V, rho, None)
    CL = ac.mass * ac.gravity / (0.5 * rho * V**2 * ref.S)

    equilibrium._MODELS.clear()  # no factorisation kept from the file's own analysis
    t = time.perf_counter()
    n = sum(c.values["speed"].size for c in sweep(ac, sweep_grid(ac, [("speed", 8.0, 16.0, args.points)])))
    swept = time.perf_counter() - t
    assert n == args.points

    pick = np.linspace(0, args.points - 1, args.fresh).astype(int)
    t = time.perf_counter()
    for i in pick:
        vlm.analyse(
            vlm.build_lattice(surfaces), ref, mach=float(mach[i]), CL=float(CL[i]), cd0=cd0, options=options
        )
    fresh = (time.perf_counter() - t) / args.fresh * args.points

    size = vlm.build_lattice(surfaces).size
    nodes = vlm.solver.mach_nodes(float(mach.min()), float(mach.max())).size
    print(f"lattice airplane, {size} vortices, speed sweep of {args.points} points (Mach {mach.min():.3f} to "
          f"{mach.max():.3f}, {nodes} factorisations):")  # fmt: skip
    print(f"  sweep (trim, derivatives, linear model, named modes): {swept:8.2f} s")
    print(f"  {args.points} fresh lattice analyses (trim and derivatives only), scaled from {args.fresh}: "
          f"{fresh:8.2f} s")  # fmt: skip
    ratio = swept / fresh
    print(f"  ratio {ratio:.3f} (goal < 0.05): {'met' if ratio < 0.05 else 'NOT met'}")


if __name__ == "__main__":
    main()
