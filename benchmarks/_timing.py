"""Shared by the benchmark scripts."""

from __future__ import annotations

import time


def best(fn, repeat: int = 3, warm: bool = False) -> float:
    """The shortest of ``repeat`` wall-clock times of fn() [s]; ``warm`` runs it once first, untimed (to load or
    compile what it needs)."""
    if warm:
        fn()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)
