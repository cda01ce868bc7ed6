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


# Long enough (about 0.1 s of C++ on the development machine) that a short plan started in another
# thread while it runs has ample time to finish first.
LONGER = heptaplan.Options(path={"optimizer": "paper-ga", "generations": 2000}, duration={"search": "ga"})


def test_a_short_plan_finishes_while_a_long_one_runs(scene):
    # Were the GIL held while C++ plans, the second thread could not even return from its sleep
    # until the long plan was over, and would finish after it. Time-sliced on one busy core or
    # not, a plan of about 1 ms started 5 ms into one of about 100 ms finishes first. (An earlier
    # form of this test measured how long both threads were between entering and leaving
    # plan(), which waiting for the GIL also counts: it passed with the GIL held.)
    finished = {}
    entering = threading.Event()

    def long_plan():
        entering.set()
        heptaplan.plan(scene.problem, LONGER, seed=1)
        finished["long"] = time.perf_counter()

    def short_plan():
        entering.wait()
        time.sleep(0.005)
        heptaplan.plan(scene.problem, scene.options, seed=1)
        finished["short"] = time.perf_counter()

    threads = [threading.Thread(target=long_plan), threading.Thread(target=short_plan)]
    [t.start() for t in threads]
    [t.join() for t in threads]
    assert finished["short"] < finished["long"]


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
