#!/usr/bin/env python3
"""Process start and whole-process `heptaplan plan` against the plan's own time (docs/benchmarks.md).

A bench, not a test: it prints medians and checks nothing. For each command it runs the CLI
--runs times and reports the median wall time (fork to exit, as a shell user sees it) and the
median CPU time of the child (user + system, from wait4: the fairer figure on a busy machine).
For `plan` it also reads the CLI's own report of the time spent planning and drawing, so that
the ratio says what the process adds to the work: loading, parsing, writing, exiting.

    python3 bench/process_start.py [--cli build/heptaplan] [--runs 41] [--markdown]
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run_once(argv, env=None):
    """(wall ms, CPU ms, stdout) of one run of argv."""
    start = time.perf_counter_ns()
    child = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
    out = child.stdout.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = (time.perf_counter_ns() - start) / 1e6
    child.returncode = os.waitstatus_to_exitcode(status)
    child.stdout.close()
    if child.returncode not in (0, 1):
        sys.exit(f"{' '.join(argv)} exited {child.returncode}")
    return wall, 1e3 * (usage.ru_utime + usage.ru_stime), out.decode()


def measure(argv, runs, env=None):
    rows = [run_once(argv, env) for _ in range(runs)]
    inside = []
    for _, _, out in rows:
        planning = re.search(r"\(([\d.]+) ms planning\)", out)
        drawing = re.search(r"\(([\d.]+) ms drawing\)", out)
        if planning and drawing:
            inside.append(float(planning.group(1)) + float(drawing.group(1)))
    return {
        "wall": statistics.median(r[0] for r in rows),
        "cpu": statistics.median(r[1] for r in rows),
        "inside": statistics.median(inside) if inside else None,
    }


def with_optimizer(scene, optimizer, folder):
    """A copy of `scene` whose planner.optimizer is `optimizer`."""
    text = Path(scene).read_text()
    text = re.sub(r"^planner:.*$", lambda m: m.group(0) + f"\n  optimizer: {optimizer}", text, count=1, flags=re.M)
    copy = Path(folder) / f"{Path(scene).stem}_{optimizer}.yaml"
    copy.write_text(text)
    return str(copy)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=str(ROOT / "build" / "heptaplan"))
    parser.add_argument("--runs", type=int, default=41)
    parser.add_argument("--scene", default=str(ROOT / "examples" / "paper_case_1.yaml"))
    parser.add_argument("--markdown", action="store_true", help="print a Markdown table")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "out")
        cases = [
            ("`/bin/true` (the floor: fork, exec, exit)", ["/bin/true"]),
            ("`heptaplan --help`", [args.cli, "--help"]),
            (f"`heptaplan plan {Path(args.scene).name}` (its own optimizer)", [args.cli, "plan", args.scene, "-o", out]),
            (f"`heptaplan plan` of it with `optimizer: paper-ga`",
             [args.cli, "plan", with_optimizer(args.scene, "paper-ga", tmp), "-o", out]),
        ]
        results = [(name, measure(argv, args.runs)) for name, argv in cases]

    if args.markdown:
        print("| process | median wall | median CPU | plan + draw inside | wall / inside |")
        print("| --- | --- | --- | --- | --- |")
    for name, r in results:
        inside = f"{r['inside']:.1f} ms" if r["inside"] is not None else "-"
        ratio = f"{r['wall'] / r['inside']:.2f}" if r["inside"] else "-"
        if args.markdown:
            print(f"| {name} | {r['wall']:.1f} ms | {r['cpu']:.1f} ms | {inside} | {ratio} |")
        else:
            print(f"{name:60s} wall {r['wall']:7.1f} ms  CPU {r['cpu']:7.1f} ms  inside {inside:>9s}  ratio {ratio}")


if __name__ == "__main__":
    main()
