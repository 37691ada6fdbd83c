#!/usr/bin/env python3
"""The circle manoeuvre with lumbricus's peers: SciPy solve_ivp (RK45) and GNU Octave ode45.

The same work as lumbricus_circle (SurgeYaw, fang2021 preset, F_L = 10 N, F_R = -5 N, from
rest, 60 s) at rtol 1e-3 / atol 1e-6 (ode45's defaults) and rtol 1e-10 / atol 1e-12. The
constants come from the lumbricus_circle binary (read from the library's preset, not retyped).
For each peer and tolerance: CPU time of the process per manoeuvre (median of repeats; CPU
time rather than wall time because the machine is shared), speed ratio peer / lumbricus, and
agreement of the final state with lumbricus.

Agreement: e_i = |x_i - x_ref_i| / max(1, |x_ref_i|) over the state [x y psi u r], with x_ref
lumbricus's final state at the tight tolerance; a solver agrees at tolerance rtol if
max_i e_i <= 100 rtol: the global error of 60 s of circling is a few local tolerances per
radian turned, and the psi error makes the position error (observed: about 2 rtol at 1e-3,
0.5 rtol at 1e-10; the errors are printed).

Usage: run_peers.py path/to/lumbricus_circle [--no-octave] [--json] [--markdown PATH]
  --markdown PATH  also writes the table as Markdown: the one table that README.md and
                   docs/performance.md show (scripts/update-performance-docs.py splices it in).
Exit status: 0 if every solver that ran agrees, 1 otherwise.
"""
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def surge_yaw(c):
    m_u, m_r, X_uu, N_rr, L_L, L_R, F_L, F_R = (c[k] for k in
                                                ("m_u", "m_r", "X_uu", "N_rr", "L_L", "L_R",
                                                 "F_L", "F_R"))

    def f(_t, y):
        x, yy, psi, u, r = y
        return [u * math.cos(psi), u * math.sin(psi), r,
                (-X_uu * u * abs(u) + F_L + F_R) / m_u,
                (-N_rr * r * abs(r) + L_L * F_L - L_R * F_R) / m_r]
    return f


def run_scipy(c, rtol, atol):
    from scipy.integrate import solve_ivp
    f = surge_yaw(c)
    times, sol = [], None
    reps = 7 if rtol > 1e-6 else 3
    for _ in range(reps):
        t0 = time.process_time()
        sol = solve_ivp(f, (0.0, c["t1"]), [0.0] * 5, method="RK45", rtol=rtol, atol=atol)
        times.append(time.process_time() - t0)
    assert sol.success, sol.message
    accepted = len(sol.t) - 1
    # RK45: 2 evaluations to start (f0 and the starting-step probe), 6 per trial step.
    rejected = (sol.nfev - 2) // 6 - accepted
    return statistics.median(times), list(sol.y[:, -1]), accepted, rejected


def run_octave(c, rtol, atol):
    exe = shutil.which("octave-cli") or shutil.which("octave")
    if exe is None:
        return None
    reps = 5 if rtol > 1e-6 else 3
    args = [exe, "--no-gui", "--quiet", "--norc", str(HERE / "circle_octave.m")]
    args += [repr(float(c[k])) for k in ("m_u", "m_r", "X_uu", "N_rr", "L_L", "L_R", "F_L",
                                          "F_R", "t1")]
    args += [repr(rtol), repr(atol), str(reps)]
    out = subprocess.run(args, check=True, capture_output=True, text=True).stdout.split()
    return float(out[0]), [float(v) for v in out[1:6]], int(out[6]), None


def error(state, ref):
    return max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(state, ref))


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


# The targets of #16: lumbricus at least this many times faster than each peer.
TARGET_SCIPY = 250
TARGET_OCTAVE = 3000


def markdown_table(rows, octave_ran):
    """The peers table (Markdown), one row per tolerance: lumbricus, SciPy, Octave."""
    by_tol = {}
    for r in rows:
        by_tol.setdefault(r["rtol"], {})[r["solver"]] = r
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    out = [f"Circle manoeuvre (60 s, SurgeYaw, F_L = 10 N, F_R = -5 N, from rest), CPU time per "
           f"manoeuvre, one run of `scripts/run-benchmarks.sh` on {os.cpu_count()} x "
           f"{cpu_model()} (load {load:.1f}); in parentheses the accepted steps and the rejected "
           f"trials (Octave: output points, its rejections are not reported); targets (#16): "
           f"lumbricus >= {TARGET_SCIPY}x SciPy and >= {TARGET_OCTAVE}x Octave.", "",
           "| tolerance | lumbricus dopri5 | SciPy RK45 | SciPy / lumbricus | Octave ode45 "
           "| Octave / lumbricus | max error vs reference |",
           "|---|---|---|---|---|---|---|"]

    def steps(r):
        return f"{r['steps']}" + ("" if r["rejected"] is None else f" + {r['rejected']}")

    def t(r):
        s = r["seconds"]
        return f"{s * 1e6:.1f} us" if s < 1e-3 else f"{s * 1e3:.2f} ms"

    for rtol in sorted(by_tol, reverse=True):
        runs = by_tol[rtol]
        lum = runs["lumbricus dopri5"]
        sp = runs.get("SciPy RK45")
        oc = runs.get("Octave ode45")
        cells = [f"rtol {rtol:g}", f"{t(lum)} ({steps(lum)})"]
        for peer, target in ((sp, TARGET_SCIPY), (oc, TARGET_OCTAVE)):
            if peer is None:
                cells += ["not run" if peer is oc and not octave_ran else "n/a", ""]
            else:
                ratio = peer["ratio_vs_lumbricus"]
                cells += [f"{t(peer)} ({steps(peer)})",
                          f"{ratio:.0f}x ({'met' if ratio >= target else 'missed'})"]
        cells.append(f"{max(r['error_vs_reference'] for r in runs.values()):.1e}")
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    data = json.loads(subprocess.run([sys.argv[1]], check=True, capture_output=True,
                                     text=True).stdout)
    use_octave = "--no-octave" not in sys.argv
    c = data["constants"]
    runs = data["runs"]
    ref = runs[-1]["state"]  # lumbricus at the tight tolerance
    print("circle manoeuvre, 60 s, SurgeYaw (fang2021): constants from lumbricus_circle:")
    print("  " + ", ".join(f"{k} = {v:.10g}" for k, v in c.items()))
    if use_octave and not (shutil.which("octave-cli") or shutil.which("octave")):
        print("  GNU Octave is not installed (scripts/install-deps.sh octave failed?): "
              "Octave skipped, SciPy only")
        use_octave = False
    ok = True
    rows = []
    for run in runs:
        rtol, atol = run["rtol"], run["atol"]
        limit = 100 * rtol
        lum_t = run["seconds"]
        results = [("lumbricus dopri5", lum_t, run["state"], run["steps"], run["rejected"])]
        results.append(("SciPy RK45",) + run_scipy(c, rtol, atol))
        if use_octave:
            o = run_octave(c, rtol, atol)
            if o is not None:
                results.append(("Octave ode45",) + o)
        print(f"\nrtol {rtol:g}, atol {atol:g}  (agreement limit: max rel. error vs lumbricus "
              f"tight <= {limit:g})")
        print(f"  {'solver':<18} {'cpu/run':>12} {'steps':>6} {'vs lumbricus':>13} "
              f"{'err vs ref':>11} {'err vs lum':>11}  final [x y psi u r]")
        for name, t, state, steps, rejected in results:
            e_ref = error(state, ref)
            e_lum = error(state, run["state"])
            agree = e_ref <= limit
            ok = ok and agree
            ratio = t / lum_t
            print(f"  {name:<18} {t * 1e3:>10.4f}ms {steps:>6} {ratio:>12.1f}x {e_ref:>11.2e} "
                  f"{e_lum:>11.2e}  [{', '.join(f'{v:.9f}' for v in state)}]"
                  f"{'' if agree else '  DISAGREES'}")
            rows.append({"rtol": rtol, "solver": name, "seconds": t, "steps": steps,
                         "rejected": rejected,
                         "ratio_vs_lumbricus": ratio, "error_vs_reference": e_ref,
                         "state": state})
        for name, t, _, _, _ in results[1:]:
            target = TARGET_SCIPY if name.startswith("SciPy") else TARGET_OCTAVE
            met = t / lum_t >= target
            print(f"  target: lumbricus >= {target}x faster than {name}: "
                  f"{t / lum_t:.0f}x ({'met' if met else 'MISSED'})")
    if "--json" in sys.argv:
        print(json.dumps(rows))
    if "--markdown" in sys.argv:
        path = sys.argv[sys.argv.index("--markdown") + 1]
        Path(path).write_text(markdown_table(rows, use_octave))
    print("\nall solvers agree" if ok else "\nSOME SOLVER DISAGREES")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
