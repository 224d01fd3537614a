#!/usr/bin/env python3
"""bench/dask/scaling.py: wall time of the same work serially and on a local Dask cluster, in one run.

  bench/dask/scaling.py [--matches 20] [--half-time 300] [--workers 2]
                        [--particles 12] [--scenarios 40] [--out DIR]

1. A series of --matches on fs_server (tools/series.py, learned vs static, seeds 1..N): serial, then
   --workers N; the two tables must be equal (fs_server is deterministic by seed).
2. One PSO generation (fs_tune --iterations 0: the initial swarm's --particles evaluations on --scenarios engine
   attacks, then a 1-scenario held-out table): fs_tune with 1 thread, fs_tune with N threads (its default on an
   N-core machine), and tools/tune.py --workers N; all three must write the same weights.
Prints a Markdown table of the wall times and each ratio to the serial time. Run it on a quiet machine: other
load changes the figures.
"""
import argparse
import filecmp
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PY = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def timed(cmd, log):
    start = time.monotonic()
    with open(log, "w") as f:
        code = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT, cwd=ROOT)
    if code != 0:
        sys.exit(f"scaling: failed (exit {code}): {' '.join(cmd)}; see {log}")
    return time.monotonic() - start


def series_table(log):
    """Per-match figures in seed order and the tables, without progress bars and worker names."""
    text = open(log).read()
    matches = sorted((int(s), rest) for s, rest in re.findall(r"match +(\d+): (.*?)(?:  worker \S+)?$", text, re.M))
    table = text[text.find("\nlearned vs static:"):].splitlines()
    return matches, [line for line in table if line and not line.startswith("played on:")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--matches", type=int, default=20)
    ap.add_argument("--half-time", type=int, default=300, help="seconds of 10 cycles (300: full matches)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--particles", type=int, default=12)
    ap.add_argument("--scenarios", type=int, default=40)
    ap.add_argument("--out", default="out/scaling")
    a = ap.parse_args()
    if min(a.matches, a.half_time, a.workers, a.particles, a.scenarios) < 1:
        ap.error("every count must be >= 1")
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    series = [PY, "tools/series.py", "--left", "learned", "--right", "static", "-n", str(a.matches),
              "--half-time", str(a.half_time)]
    rows = []
    serial = timed(series + ["--out", f"{out}/series-serial"], f"{out}/series-serial.txt")
    rows.append((f"series of {a.matches} matches (half time {a.half_time} s)", "serial", serial, serial))
    dask = timed(series + ["--workers", str(a.workers), "--out", f"{out}/series-dask"], f"{out}/series-dask.txt")
    rows.append(("", f"--workers {a.workers}", dask, serial))
    same_series = series_table(f"{out}/series-serial.txt") == series_table(f"{out}/series-dask.txt")

    fs_tune = os.path.join(os.environ.get("FS_BIN") or os.path.join(ROOT, "build", "bin"), "fs_tune")
    tune = ["--scenarios", str(a.scenarios), "--particles", str(a.particles), "--iterations", "0",
            "--test-scenarios", "1", "--seed", "1"]
    one = timed([fs_tune] + tune + ["--threads", "1", "--out", f"{out}/pso-1.json"], f"{out}/pso-1.txt")
    rows.append((f"one PSO generation ({a.particles} particles x {a.scenarios} engine attacks)", "1 thread", one, one))
    threads = timed([fs_tune] + tune + ["--threads", str(a.workers), "--out", f"{out}/pso-t.json"],
                    f"{out}/pso-t.txt")
    rows.append(("", f"{a.workers} threads, one process", threads, one))
    dask_pso = timed([PY, "tools/tune.py", "--workers", str(a.workers)] + tune +
                     ["--threads", "1", "--out", f"{out}/pso-dask.json"], f"{out}/pso-dask.txt")
    rows.append(("", f"tools/tune.py --workers {a.workers}", dask_pso, one))
    same_pso = all(filecmp.cmp(f"{out}/pso-1.json", f"{out}/pso-{k}.json", shallow=False) for k in ("t", "dask"))

    print(f"| work | how | wall s | serial / this |\n|---|---|---|---|")
    for what, how, seconds, base in rows:
        print(f"| {what} | {how} | {seconds:.1f} | {base / seconds:.2f} |")
    print(f"series tables equal: {'yes' if same_series else 'NO'}; PSO weights equal: {'yes' if same_pso else 'NO'}"
          f" (logs in {out})")
    return 0 if same_series and same_pso else 1


if __name__ == "__main__":
    sys.exit(main())
