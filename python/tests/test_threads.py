"""plan() releases the GIL: plans in several Python threads run at the same time."""

import hashlib
import os
import threading
import time

import pytest

import heptaplan
from conftest import scene_path


@pytest.fixture(scope="module")
def scene():
    return heptaplan.load_scene(scene_path("paper_case_1"))


# Plans long enough (tens of ms of C++ each) that starting a thread is a small part of one: the
# default plan of paper case 1 takes about 10 ms, too short for the overlap measured below.
LONG = heptaplan.Options(path={"optimizer": "paper-ga", "generations": 400}, duration={"search": "ga"})


def plans(scene, seeds):
    return [heptaplan.plan(scene.problem, scene.options, seed=s).success for s in seeds]


def test_python_runs_while_a_plan_runs(scene):
    # A paper-mode plan takes tens of ms of C++; Python code in another thread goes on meanwhile.
    ticks = 0
    planner = threading.Thread(target=lambda: [heptaplan.plan(scene.problem, LONG, seed=s) for s in (1, 2, 3)])
    planner.start()
    while planner.is_alive():
        ticks += 1
        time.sleep(0.0005)
    assert ticks > 20


def both_inside(intervals):
    """Seconds during which both threads were inside plan() at once."""
    events = sorted([(t, +1) for a, b in intervals for t in (a,)] + [(t, -1) for a, b in intervals for t in (b,)])
    inside, since, total = 0, 0.0, 0.0
    for t, change in events:
        if inside == 2:
            total += t - since
        inside += change
        since = t
    return total


def timed_plans(scene, seeds, intervals):
    for seed in seeds:
        started = time.perf_counter()
        heptaplan.plan(scene.problem, LONG, seed=seed)
        intervals.append((started, time.perf_counter()))


def in_two_threads(scene, seeds):
    intervals = [[], []]
    threads = [threading.Thread(target=timed_plans, args=(scene, seeds[i::2], intervals[i])) for i in range(2)]
    started = time.perf_counter()
    [t.start() for t in threads]
    [t.join() for t in threads]
    return time.perf_counter() - started, intervals[0] + intervals[1]


def test_plans_in_two_threads_run_at_the_same_time(scene):
    # Were the GIL held while C++ plans, one thread could not even call plan() while the other
    # is in it. Whatever the cores are doing, the two threads are inside plan() together.
    wall, intervals = in_two_threads(scene, list(range(1, 9)))
    assert both_inside(intervals) > 0.6 * wall


def ratio_of_two_threads(work, items):
    """Wall time of work(items) split over two threads, as a share of it in one."""
    started = time.perf_counter()
    work(items)
    serial = time.perf_counter() - started
    threads = [threading.Thread(target=work, args=(items[i::2],)) for i in range(2)]
    started = time.perf_counter()
    [t.start() for t in threads]
    [t.join() for t in threads]
    return (time.perf_counter() - started) / serial


def hashing(blocks):
    for block in blocks:
        hashlib.sha256(block).digest()  # releases the GIL: a workload known to run in parallel


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="needs two cores")
def test_two_threads_plan_in_less_wall_time_than_one(scene):
    def planning(seeds):
        for seed in seeds:
            heptaplan.plan(scene.problem, LONG, seed=seed)

    blocks = [bytes(8 << 20)] * 8
    planning([1, 2])  # warm up
    measured = []
    for _ in range(5):  # the machine is shared: each attempt beside a workload known to run in parallel
        hashing_ratio = ratio_of_two_threads(hashing, blocks)
        planning_ratio = ratio_of_two_threads(planning, list(range(1, 9)))
        if hashing_ratio >= 0.7:
            continue  # no second core for this process just now (CI once saw 0.73 beside a starved plan)
        measured.append((round(planning_ratio, 2), round(hashing_ratio, 2)))
        if planning_ratio < 0.8 or planning_ratio < hashing_ratio + 0.1:
            return
    # One attempt beside a parallel workload can still be starved (the host's other vCPU comes
    # and goes): a failure needs two.
    if len(measured) < 2:
        pytest.skip(f"a second core for this process in fewer than two attempts: {measured}")
    pytest.fail(f"two planning threads did not beat one as two hashing threads did: (planning, hashing) {measured}")


def test_threads_give_the_same_results(scene):
    seeds = [1, 2, 3, 4]
    serial = [heptaplan.plan(scene.problem, scene.options, seed=s).to_json() for s in seeds]
    threaded = [None] * len(seeds)

    def one(i):
        threaded[i] = heptaplan.plan(scene.problem, scene.options, seed=seeds[i]).to_json()

    threads = [threading.Thread(target=one, args=(i,)) for i in range(len(seeds))]
    [t.start() for t in threads]
    [t.join() for t in threads]
    strip = lambda text: text[: text.index('"timing"')]
    assert list(map(strip, threaded)) == list(map(strip, serial))
