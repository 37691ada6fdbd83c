#!/usr/bin/env python3
"""The Python bindings' speed (not a test: nothing here is asserted by the test suite).

1. The paper's 60 s circle manoeuvre (SurgeYaw, fang2021, F_L = 10 N, F_R = -5 N, from rest)
   called from Python with lumbricus (dopri5, rtol 1e-3, atol 1e-6, observed at 0 and 60 s)
   against SciPy solve_ivp RK45 on the same equations (Eq. 4, constants read from the bound
   preset) at the same tolerances, in this process. Target: lumbricus >= 50x faster.
2. The 41 x 41 Fig. 13 turning map (F_L, F_R in [-10, 10] N, one thread) from Python against
   the same map in C++ (tests/reference.cpp --time-map), in interleaved rounds. Target: within
   10 %.

CPU time (time.process_time, std::clock), median of repeats: the machine may be shared.

Usage: PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/bench_python.py \
           build/python/lumbricus_python_reference [--json]
"""

import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

import lumbricus as lb


def cpu(fn, reps):
    times = []
    out = None
    for _ in range(reps):
        t0 = time.process_time()
        out = fn()
        times.append(time.process_time() - t0)
    return statistics.median(times), out


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    # One CPU for this process and the C++ child it starts (the affinity is inherited): the
    # two vCPUs of this project's VM differ by ~1.4x in speed (the same map takes 1.3 ms on one
    # and 1.9 ms on the other), so unpinned processes compare two different machines.
    cpu_id = None
    if hasattr(os, "sched_setaffinity"):
        cpu_id = max(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpu_id})
    thrust = [10.0, -5.0, 0.0, 0.0]
    model = lb.Model("surge-yaw", lb.presets.fang2021())
    v = model.vehicle
    m_u = v.mass_matrix[0, 0]
    m_r = v.mass_matrix[5, 5]
    X_uu, N_rr = v["X_uu"], v["N_r|r|"]
    L_L, L_R = v.thruster_matrix[5, 0], -v.thruster_matrix[5, 1]
    F_L, F_R = thrust[0], thrust[1]

    def f(_t, y):
        x, yy, psi, u, r = y
        return [u * math.cos(psi), u * math.sin(psi), r,
                (-X_uu * u * abs(u) + F_L + F_R) / m_u,
                (-N_rr * r * abs(r) + L_L * F_L - L_R * F_R) / m_r]

    lum_t, run = cpu(lambda: lb.simulate(model, thrust, 60.0, 60.0, stepper="dopri5",
                                         rtol=1e-3, atol=1e-6, initial_step=0.01), 201)
    sci_t, sol = cpu(lambda: solve_ivp(f, (0.0, 60.0), [0.0] * 5, method="RK45", rtol=1e-3,
                                       atol=1e-6), 7)
    assert sol.success
    lum_state = run.model_states[-1]
    err = float(np.max(np.abs(sol.y[:, -1] - lum_state) / np.maximum(1.0, np.abs(lum_state))))

    # Interleaved rounds, so that both sides see the same machine: on a shared VM a neighbour
    # on the other hyperthread inflates CPU time by up to ~1.8x for as long as it runs, and
    # one block of Python repeats followed by one block of C++ repeats compares two different
    # machines. Each round: 9 maps from Python, then 9 in C++; the ratio is the median of the
    # rounds' ratios of medians.
    grid = lb.linspace(-10.0, 10.0, 41)
    py_times, cpp_times, ratios = [], [], []
    for _ in range(15):
        py_round, _ = cpu(lambda: lb.turning_map(model, grid, grid, threads=1), 9)
        out = subprocess.run([sys.argv[1], "--time-map", "9"], check=True, capture_output=True,
                             text=True).stdout.split("\n")
        cpp_round = statistics.median(float(line.split()[0]) for line in out if line.strip())
        py_times.append(py_round)
        cpp_times.append(cpp_round)
        ratios.append(py_round / cpp_round)
    py_map_t = statistics.median(py_times)
    cpp_map_t = statistics.median(cpp_times)
    map_ratio = statistics.median(ratios)

    res = {
        "circle_lumbricus_s": lum_t, "circle_scipy_s": sci_t, "circle_ratio": sci_t / lum_t,
        "circle_steps_lumbricus": run.steps, "circle_steps_scipy": len(sol.t) - 1,
        "circle_final_state_rel_diff": err,
        "map_python_s": py_map_t, "map_cpp_s": cpp_map_t, "map_ratio": map_ratio,
        "map_ratio_spread": [min(ratios), max(ratios)],
    }
    print("circle manoeuvre, 60 s, dopri5 / RK45 at rtol 1e-3, atol 1e-6 (CPU time, median):")
    print(f"  lumbricus from Python  {lum_t * 1e6:10.1f} us  ({run.steps} steps)")
    print(f"  SciPy solve_ivp RK45   {sci_t * 1e6:10.1f} us  ({len(sol.t) - 1} steps)")
    print(f"  ratio                  {sci_t / lum_t:10.1f} x   (target >= 50)"
          f"   final states differ by {err:.1e} (relative)")
    print(f"turning map 41 x 41 (SurgeYaw, one thread, CPU time, median; both on CPU {cpu_id}):")
    print(f"  from Python            {py_map_t * 1e3:10.2f} ms")
    print(f"  C++                    {cpp_map_t * 1e3:10.2f} ms")
    print(f"  Python / C++           {map_ratio:10.3f}     (target <= 1.10; median of 15 "
          f"interleaved rounds, {min(ratios):.3f} .. {max(ratios):.3f})")
    if "--json" in sys.argv:
        print(json.dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
