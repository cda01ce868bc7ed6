"""Python's overhead per plan: heptaplan.plan() timed from Python against the C++ plan's own time.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/overhead.py [--runs N] [SCENE]

Each run plans SCENE (default paper case 1) with its own seed, so every run does the same work;
the overhead of a run is its wall time seen from Python minus result.timing.total_seconds (what
plan() measures inside C++): the checks and copies of the bindings, the GIL, building the Result.
Prints medians over the runs. A benchmark, not a test: run it on a quiet machine.
"""

import argparse
import os
import statistics
import time

import heptaplan

here = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", nargs="?", default=os.path.join(here, "..", "..", "examples", "paper_case_1.yaml"))
    parser.add_argument("--runs", type=int, default=200)
    args = parser.parse_args()
    scene = heptaplan.load_scene(args.scene)
    for _ in range(5):  # warm up: caches, lazy initialisation of the libraries
        heptaplan.plan(scene.problem, scene.options)
    wall, inside = [], []
    for _ in range(args.runs):
        started = time.perf_counter()
        result = heptaplan.plan(scene.problem, scene.options)
        wall.append(time.perf_counter() - started)
        inside.append(result.timing.total_seconds)
    overhead = [w - i for w, i in zip(wall, inside)]
    cpp, python, extra = statistics.median(inside), statistics.median(wall), statistics.median(overhead)
    print(f"{scene.problem.name}, seed {scene.options.seed}, {args.runs} runs (medians)")
    print("| what | time |")
    print("| --- | --- |")
    print(f"| C++ plan (result.timing.total_seconds) | {1e3 * cpp:.2f} ms |")
    print(f"| heptaplan.plan() seen from Python | {1e3 * python:.2f} ms |")
    print(f"| Python's overhead per plan | {1e6 * extra:.1f} µs ({100 * extra / cpp:.2f}% of the plan) |")


if __name__ == "__main__":
    main()
