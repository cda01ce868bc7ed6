#!/usr/bin/env python3
"""Plans in two Python threads against one (heptaplan.plan releases the GIL; docs/python.md).

A bench, not a test: it prints medians and checks nothing (a timed unit test failed on a shared
VM whenever its second vCPU came and went). Each attempt times eight paper-mode plans of paper
case 1 (400 generations, ~30 ms each) in one thread, then split over two, and does the same
for SHA-256 hashing, a workload known to run in parallel, as the yardstick of the moment.
python_tests' test_plans_in_two_threads_run_at_the_same_time checks the GIL release itself.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_threads.py [--attempts 9]
"""

import argparse
import hashlib
import statistics
import threading
import time
from pathlib import Path

import heptaplan

ROOT = Path(__file__).resolve().parent.parent


def ratio_of_two_threads(work, items):
    """Wall time of work(items) split over two threads, as a share of it in one."""
    started = time.perf_counter()
    work(items)
    serial = time.perf_counter() - started
    threads = [threading.Thread(target=work, args=(items[i::2],)) for i in range(2)]
    started = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return (time.perf_counter() - started) / serial


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--attempts", type=int, default=9)
    args = parser.parse_args()
    scene = heptaplan.load_scene(str(ROOT / "examples" / "paper_case_1.yaml"))
    long = heptaplan.Options(path={"optimizer": "paper-ga", "generations": 400}, duration={"search": "ga"})

    def planning(seeds):
        for seed in seeds:
            heptaplan.plan(scene.problem, long, seed=seed)

    def hashing(blocks):
        for block in blocks:
            hashlib.sha256(block).digest()

    planning([1, 2])  # warm up
    blocks = [bytes(8 << 20)] * 8
    plans, hashes = [], []
    for _ in range(args.attempts):
        hashes.append(ratio_of_two_threads(hashing, blocks))
        plans.append(ratio_of_two_threads(planning, list(range(1, 9))))
    print(f"two threads / one, median of {args.attempts} attempts (min-max):")
    print(f"  planning {statistics.median(plans):.2f} ({min(plans):.2f}-{max(plans):.2f})")
    print(f"  hashing  {statistics.median(hashes):.2f} ({min(hashes):.2f}-{max(hashes):.2f})")


if __name__ == "__main__":
    main()
