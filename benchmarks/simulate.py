"""Simulation speed: a 600 s 747 response in simulated seconds per wall second, at fixed 100 Hz and 120 Hz RK4
steps and with an adaptive integrator (scipy's RK45 on the Python right-hand side), beside JSBSim's own B747
at its 120 Hz (optional `jsbsim`; skipped with a message if missing), and a batched Monte Carlo (N aircraft
with scattered coefficients in one compiled integration) in aircraft-seconds per wall second. Each timing is
the best of three runs after a first one that loads (or compiles) the numba kernels.

Goals (issue 4): at least JSBSim's rate at a matched fixed step; the batched mode at 10k aircraft-seconds per
wall second.

    python benchmarks/simulate.py [--duration 600] [--batch 10000]
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from _timing import best  # noqa: E402  (benchmarks/ is the script's folder)

from stabcli import load_aircraft  # noqa: E402
from stabcli.analysis import nonlinear_params  # noqa: E402
from stabcli.core import dynamics  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=600.0)
    ap.add_argument("--batch", type=int, default=10_000)
    args = ap.parse_args()
    params = nonlinear_params(load_aircraft(str(ROOT / "aircraft/747.yaml")))
    x0, _ = dynamics.reference_state(params)
    x0[2] += 235.9 * math.radians(2)  # a 2 deg angle-of-attack disturbance

    def f(t, x):
        return dynamics.derivatives(t, x, params)

    rates = {}
    for hz in (100, 120):
        dt = 1 / hz
        steps = round(args.duration / dt)
        rates[hz] = args.duration / best(lambda dt=dt, n=steps: dynamics.integrate(params, x0, dt, n), warm=True)
        print(f"stabcli, fixed step {hz} Hz (RK4)       {rates[hz]:10,.0f} simulated s per wall s")
    from scipy.integrate import solve_ivp

    t = time.perf_counter()
    sol = solve_ivp(f, (0, args.duration), x0, method="RK45", rtol=1e-6, atol=1e-8)
    adaptive = args.duration / (time.perf_counter() - t)
    print(f"stabcli, adaptive RK45 (rtol 1e-6)      {adaptive:10,.0f} simulated s per wall s ({sol.t.size} steps)")
    try:
        import jsbsim
    except ImportError:
        print("JSBSim B747 at 120 Hz: skipped (pip install jsbsim to compare)")
    else:
        fdm = jsbsim.FGFDMExec(None)
        fdm.set_debug_level(0)
        fdm.set_output_path(tempfile.mkdtemp())
        fdm.load_model("B747")
        for key, value in (("ic/lat-geod-deg", 47), ("ic/long-gc-deg", -122), ("ic/psi-true-deg", 0),
                           ("ic/h-sl-ft", 35000), ("ic/mach", 0.8), ("ic/gamma-deg", 0)):  # fmt: skip
            fdm[key] = value
        fdm.set_dt(1 / 120)
        fdm.run_ic()
        fdm["propulsion/set-running"] = -1
        fdm.run()
        fdm.do_trim(1)
        t = time.perf_counter()
        while fdm.get_sim_time() < args.duration:
            fdm.run()
        jsb = args.duration / (time.perf_counter() - t)
        print(f"JSBSim B747, fixed step 120 Hz           {jsb:10,.0f} simulated s per wall s")
        print(f"  ratio at 120 Hz {rates[120] / jsb:.1f} (goal >= 1)")
    n, seconds, dt = args.batch, 10.0, 0.01
    rng = np.random.default_rng(1)
    scatter = rng.normal(1.0, 0.1, (n, params.coefficients.size))  # 10 % coefficient scatter
    batch = params._replace(coefficients=params.coefficients[None] * scatter)
    x = np.repeat(x0[None], n, axis=0)
    wall = best(lambda: dynamics.integrate(batch, x, dt, round(seconds / dt), every=100), repeat=1, warm=True)
    rate = n * seconds / wall
    print(f"batched Monte Carlo, {n} aircraft, 100 Hz  {rate:10,.0f} aircraft-seconds per wall s (goal 10,000)")


if __name__ == "__main__":
    main()
