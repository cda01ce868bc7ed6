"""A study on a LocalCluster of two worker processes, also when one of them dies mid-study."""

import os

import pytest

import heptaplan
from conftest import scene_path

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = distributed.Client(cluster)
    client.wait_for_workers(2)
    yield client
    client.close()
    cluster.close()


def test_a_cluster_study_equals_the_in_process_one(client, tmp_path):
    seeds = range(1, 21)
    on_cluster = heptaplan.study(scene_path("paper_case_1"), seeds, client=client, out=tmp_path / "c.csv", progress=False)
    here = heptaplan.study(scene_path("paper_case_1"), seeds, out=tmp_path / "p.csv", progress=False)
    timing = ("path_seconds", "duration_seconds", "total_seconds")
    strip = lambda rows: [{k: v for k, v in r.items() if k not in timing} for r in rows]
    assert len(on_cluster) == 20
    assert strip(on_cluster) == strip(here)


def test_a_worker_killed_mid_study_loses_no_run_and_repeats_none(client, tmp_path):
    killed = []
    seen = []

    def kill_one_worker(scene, seed, result):
        seen.append((scene, seed))
        if len(seen) == 3 and not killed:
            victim = sorted(client.scheduler_info()["workers"])[0]
            killed.append(victim)
            try:  # the worker exits while it runs a task: no reply comes back
                client.run(os._exit, 1, workers=[victim])
            except Exception:
                pass

    scenes = [scene_path("paper_case_1"), scene_path("free_space")]
    rows = heptaplan.study(scenes, range(1, 16), client=client, out=tmp_path / "s.csv", progress=False,
                           on_run=kill_one_worker)
    pairs = [(r["scene"], r["seed"]) for r in rows]
    expected = [(s, seed) for s in scenes for seed in range(1, 16)]
    assert killed and pairs == expected
    assert sorted(seen) == sorted(expected)  # each run reported exactly once
    assert len((tmp_path / "s.csv").read_text().splitlines()) == 1 + len(expected)
