"""Throughput of a study on a LocalCluster: 1 worker process against 2.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/cluster_throughput.py [--runs 400] [SCENE]

Each cluster (threads_per_worker=1) first runs a few warm-up tasks (imports on the workers),
then the timed study: RUNS seeds of SCENE (default paper case 1) through heptaplan.study. Prints
runs per second for each and their ratio. A benchmark, not a test: run it on a quiet machine.
"""

import argparse
import os
import time

import distributed

import heptaplan

here = os.path.dirname(os.path.abspath(__file__))


def throughput(workers, scene, runs):
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        client.wait_for_workers(workers)
        heptaplan.study(scene, range(100_001, 100_001 + 4 * workers), client=client, progress=False)
        started = time.perf_counter()
        rows = heptaplan.study(scene, range(1, runs + 1), client=client, progress=False)
        seconds = time.perf_counter() - started
    assert len(rows) == runs
    return runs / seconds, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene", nargs="?", default=os.path.join(here, "..", "..", "examples", "paper_case_1.yaml"))
    parser.add_argument("--runs", type=int, default=400)
    args = parser.parse_args()
    one, one_seconds = throughput(1, args.scene, args.runs)
    two, two_seconds = throughput(2, args.scene, args.runs)
    print(f"{args.runs} runs of {os.path.basename(args.scene)}, LocalCluster, 1 thread per worker process")
    print("| workers | wall time | runs per second |")
    print("| --- | --- | --- |")
    print(f"| 1 | {one_seconds:.2f} s | {one:.1f} |")
    print(f"| 2 | {two_seconds:.2f} s | {two:.1f} |")
    print(f"2 workers / 1 worker: {two / one:.2f}x")


if __name__ == "__main__":
    main()
