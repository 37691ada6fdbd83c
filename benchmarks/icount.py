#!/usr/bin/env python3
"""Instructions per call of the benchmarks' loops, library and hand-written baseline.

Runs lumbricus_icount under callgrind (valgrind --tool=callgrind, one process, the dumps
combined into one file), reads the Ir total of every dump the driver requested, and gives for
each measurement (label: kind/model/side, e.g. rk4/SurgeYaw/library)

    instructions per call = (Ir(2n calls) - Ir(n calls)) / n - the empty loop's per-call Ir

(the difference removes every one-time cost: the client requests, a first step; the empty
loop, the same range around only the optimisation barrier, is the loop's own overhead). With
--times (Google Benchmark JSON of lumbricus_benchmarks, medians when repeated) the CPU times
of the same loops stand beside the counts.

Usage: icount.py path/to/lumbricus_icount [--calls N] [--valgrind PATH] [--out DIR]
                 [--times benchmarks.json] [--markdown PATH] [--json PATH] [--check]
  --calls N   chained calls per measurement (default 1000; the circle manoeuvre runs 1 and 2)
  --out DIR   where callgrind writes (default ./icount): DIR/callgrind.out, DIR/driver.txt
  --markdown  the instruction-count table that README.md and docs/performance.md show
              (scripts/update-performance-docs.py writes the same table there, from the --json
              file and the --times file, both stored in docs/performance-data/)
  --json      the counts per call, and times_date: the date of the --times run
  --check     also checks that the counting worked: every measurement the driver announced
              was dumped, every count is positive, 2n calls cost twice n calls (within 5 % plus
              100 instructions of fixed cost), the driver's agreement checks passed
Exit status: 0; 1 if the driver failed or (with --check) a check failed; 3 if valgrind is not
available (nothing was counted).
"""
import datetime
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

MODELS = ("Surge", "Heave", "SurgeYaw", "Planar", "Vertical", "SixDofEuler", "SixDofQuaternion")
MODEL_TITLES = ("Surge", "Heave", "SurgeYaw", "Planar", "Vertical", "SixDof Euler",
                "SixDof quat.")
KINDS = (("derivative", "derivative"), ("rk4", "rk4 step"),
         ("dopri5_controlled", "controlled dopri5 step (1e-8)"), ("tick", "real-time tick"))
CIRCLES = (("rtol1e-3", "rtol 1e-3", "circle_dopri5/rtol1e-3"),
           ("rtol1e-10", "rtol 1e-10", "circle_dopri5/rtol1e-10"))


def arg(name, default=None):
    if name in sys.argv:
        i = sys.argv.index(name)
        if i + 1 >= len(sys.argv):
            raise SystemExit(f"icount.py: {name} needs a value")
        return sys.argv[i + 1]
    return default


def parse_dumps(path):
    """{dump name: Ir} from a combined callgrind output file."""
    dumps, name = {}, None
    trigger = "desc: Trigger: Client Request: "
    for line in Path(path).read_text().splitlines():
        if line.startswith(trigger):
            name = line[len(trigger):].strip()
        elif line.startswith("summary:") and name is not None:
            dumps[name] = int(line.split()[1])
            name = None
    return dumps


def run_driver(driver, calls, valgrind, out):
    out.mkdir(parents=True, exist_ok=True)
    cg = out / "callgrind.out"
    if cg.exists():
        cg.unlink()
    cmd = [valgrind, "--tool=callgrind", f"--callgrind-out-file={cg}", "--combine-dumps=yes",
           "--dump-instr=no", "--dump-line=no", "--compress-strings=no", "--compress-pos=no",
           str(driver), str(calls)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    (out / "driver.txt").write_text(proc.stdout + proc.stderr)
    return proc, cg


def benchmark_times(path):
    """{run name: (cpu ns per iteration, the benchmark's JSON entry with its counters)} from
    Google Benchmark JSON; medians when the run was repeated. The machine's load when the
    benchmarks began is under "load", the time they began (ISO 8601) under "date". The one
    reader of lumbricus_benchmarks' JSON: scripts/update-performance-docs.py uses it too."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    single, median = {}, {}
    data = json.loads(Path(path).read_text())
    context = data.get("context", {})
    load = context.get("load_avg") or [None]
    single["load"] = (load[0], {})
    single["date"] = (context.get("date"), {})
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        entry = (b["cpu_time"] * scale[b.get("time_unit", "ns")], b)
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                median[name] = entry
        else:
            single[name] = entry
    single.update(median)
    return single


def fmt_date(iso):
    """A benchmark run's date (Google Benchmark's ISO 8601 context date) as YYYY-MM-DD HH:MM
    UTC; as given when it does not parse."""
    try:
        t = datetime.datetime.fromisoformat(iso)
    except (TypeError, ValueError):
        return str(iso)
    if t.tzinfo is not None:
        t = t.astimezone(datetime.timezone.utc)
    return t.strftime("%Y-%m-%d %H:%M") + (" UTC" if t.tzinfo is not None else "")


def fmt_ir(v):
    return f"{v:,.0f}" if v >= 100 else f"{v:.1f}"


def fmt_ns(v):
    return f"{v:.3g} ns" if v < 1e3 else (f"{v / 1e3:.1f} us" if v < 1e6 else
                                          f"{v / 1e6:.2f} ms")


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("--"):
        print(__doc__)
        return 2
    driver = Path(sys.argv[1])
    calls = int(arg("--calls", "1000"))
    valgrind = arg("--valgrind") or shutil.which("valgrind")
    out = Path(arg("--out", "icount"))
    check = "--check" in sys.argv
    if not valgrind or not shutil.which(valgrind):
        print("icount: valgrind is not installed: no instruction counts "
              "(scripts/install-deps.sh valgrind)")
        return 3
    proc, cg = run_driver(driver, calls, valgrind, out)
    problems = []
    if proc.returncode != 0:
        problems.append(f"the driver exited with {proc.returncode} (see {out / 'driver.txt'})")
    announced = [(m.group(1), int(m.group(2)))
                 for m in re.finditer(r"^measure (\S+) (\d+)$", proc.stdout, re.M)]
    if not announced:
        problems.append("the driver announced no measurement")
    dumps = parse_dumps(cg) if cg.exists() else {}
    per_call, raw = {}, {}
    for label, n in announced:
        once, twice = dumps.get(f"{label}/n={n}"), dumps.get(f"{label}/n={2 * n}")
        if once is None or twice is None:
            problems.append(f"{label}: no callgrind dump for n = {n} and 2n (client requests "
                            f"compiled out, or callgrind not counting?)")
            continue
        raw[label] = (n, once, twice)
        per_call[label] = (twice - once) / n
        if not (once > 0 and twice > once):
            problems.append(f"{label}: counts not increasing: {once} for {n} calls, {twice} "
                            f"for {2 * n}")
        elif abs(twice - 2 * once) > 0.05 * twice + 100:
            problems.append(f"{label}: {twice} instructions for {2 * n} calls is not about twice "
                            f"{once} for {n} calls")
    overhead = per_call.get("overhead/empty/loop", 0.0)
    net = {k: v - overhead for k, v in per_call.items() if not k.startswith("overhead/")}
    for k, v in net.items():
        if not v > 0:
            problems.append(f"{k}: {v:.1f} instructions per call after the loop overhead")
    if "library and baseline agree in every counted loop" not in proc.stdout:
        problems.append("the driver's agreement checks did not pass")

    print(f"instructions per call (callgrind, n = {calls} and 2n chained calls, the empty loop's "
          f"{overhead:.1f} instructions per iteration subtracted):")
    print(f"  {'measurement':<34} {'library':>12} {'baseline':>12} {'ratio':>7}")
    pairs = pair_up(net)
    for (kind, model), p in pairs.items():
        lib, base = p.get("library"), p.get("baseline")
        ratio = f"{lib / base:7.3f}" if lib and base else "      -"
        print(f"  {kind + '/' + model:<34} {fmt_ir(lib or 0):>12} {fmt_ir(base or 0):>12} {ratio}")

    times = benchmark_times(arg("--times")) if arg("--times") else {}
    if arg("--json"):
        Path(arg("--json")).write_text(json.dumps(
            {"calls": calls, "overhead_per_call": overhead, "instructions_per_call": net,
             "times_date": times.get("date", (None,))[0],
             "raw": {k: {"n": n, "ir_n": a, "ir_2n": b} for k, (n, a, b) in raw.items()}},
            indent=1) + "\n")
    if arg("--markdown"):
        Path(arg("--markdown")).write_text(markdown(pairs, times, calls, overhead))
    if problems:
        for p in problems:
            print(f"icount: {p}")
        if check or proc.returncode != 0:
            return 1
    elif check:
        print(f"icount: checked: {len(announced)} measurements dumped, positive, linear in n; "
              f"library and baseline agree")
    return 0


def pair_up(net):
    """{(kind, model): {"library": Ir, "baseline": Ir}} from {"kind/model/side": Ir}."""
    pairs = {}
    for label, v in net.items():
        kind, model, side = label.split("/")
        pairs.setdefault((kind, model), {})[side] = v
    return pairs


def markdown(pairs, times, calls, overhead, times_date=None):
    """The count table; times_date: the "date" of the benchmark run the counts were taken
    with (icount.json's times_date), said in the caption when the times are of another run."""
    load = times.get("load", (None,))[0]
    load = f"load {load:.1f} as the benchmarks began" if load is not None else "no times given"
    date = times.get("date", (None,))[0]
    runs = "one run of `scripts/run-benchmarks.sh`"
    if times_date is not None and date is not None and times_date != date:
        runs = (f"the counts from the run of `scripts/run-benchmarks.sh` of "
                f"{fmt_date(times_date)}, the times from the run of {fmt_date(date)}")
    out = [f"Instructions per call (callgrind, `lumbricus_icount`: the benchmarks' own loops, "
           f"{calls} chained calls, the loop's {overhead:.1f} instructions subtracted) beside "
           f"the CPU time of the same loop in `lumbricus_benchmarks` (median; {load}), each "
           f"cell library / hand-written baseline = ratio; {runs}. Target (#16): rk4 <= "
           f"1.05, dopri5 <= 1.10 (in time).", "",
           "| per call | " + " | ".join(MODEL_TITLES) + " |",
           "|---|" + "---|" * len(MODELS)]

    def cell(lib, base, fmt):
        if lib is None or base is None:
            return "-"
        return f"**{lib / base:.2f}** ({fmt(lib)} / {fmt(base)})"

    for kind, title in KINDS:
        ir_cells, t_cells = [], []
        for model in MODELS:
            p = pairs.get((kind, model), {})
            ir_cells.append(cell(p.get("library"), p.get("baseline"), fmt_ir))
            if kind == "tick":  # the loop's own histogram of tick compute times
                t = (times.get(f"realtime_loop/{model}") or
                     times.get(f"realtime_loop/{model}/real_time"))
                t_cells.append(f"p50 {fmt_ns(t[1]['p50_ns'])}, p99 {fmt_ns(t[1]['p99_ns'])}"
                               if t and "p99_ns" in t[1] else "-")
            else:
                lib = times.get(f"{kind}/{model}")
                base = times.get(f"{kind}_baseline/{model}")
                t_cells.append(cell(lib and lib[0], base and base[0], fmt_ns))
        if all(c == "-" for c in ir_cells):
            continue
        out.append(f"| {title}: instructions | " + " | ".join(ir_cells) + " |")
        time_title = "compute time" if kind == "tick" else "CPU time"
        out.append(f"| {title}: {time_title} | " + " | ".join(t_cells) + " |")
    out += ["", "| circle manoeuvre (60 s, controlled dopri5) | instructions: library / "
            "hand-written | CPU time (library) |", "|---|---|---|"]
    for tag, title, bench in CIRCLES:
        p = pairs.get(("circle", tag), {})
        t = times.get(bench)
        out.append(f"| {title} | {cell(p.get('library'), p.get('baseline'), fmt_ir)} | "
                   f"{fmt_ns(t[0]) if t else '-'} |")
    out += ["", "The real-time tick counted is `RealtimeLoop::step()` (controller, rk4 step, "
            "normalisation, state check) against the hand-written controller and rk4 step; its "
            "times are the tick compute times of the benchmark's timed `run()` (the loop's own "
            "histogram; target (#16): six-DOF p99 <= 200 ns)."]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    sys.exit(main())
