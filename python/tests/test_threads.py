"""plan() releases the GIL: plans in several Python threads run at the same time."""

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


# The speed-up of two threads over one is a bench (bench/python_threads.py), not a test: timed
# here it failed whenever the shared VM's second vCPU came and went.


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
