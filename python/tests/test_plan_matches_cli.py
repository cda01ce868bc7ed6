"""From Python, the same scene and seed give the same result as `heptaplan plan`."""

import json

import pytest

import heptaplan
from conftest import scene_path

CASES = [("paper_case_1", 7), ("paper_case_1", 3), ("vertical_plane", 2), ("five_links", 1)]


def without_timing(text):
    document = json.loads(text)
    del document["timing"]
    return document


@pytest.mark.parametrize("name,seed", CASES)
def test_result_json_equals_the_cli_s(tmp_path, run_cli, name, seed):
    run_cli("plan", scene_path(name), "-o", tmp_path, "-q", "--seed", seed)
    scene = heptaplan.load_scene(scene_path(name))
    result = heptaplan.plan(scene.problem, scene.options, seed=seed)
    assert without_timing(result.to_json()) == without_timing((tmp_path / "result.json").read_text())
    if result.success:
        assert heptaplan.trajectory_csv(result.trajectory) == (tmp_path / "trajectory.csv").read_text()


def test_the_paper_s_method_equals_the_cli_s(tmp_path, run_cli):
    text = open(scene_path("paper_case_1")).read() + "  optimizer: paper-ga\n  duration_search: ga\n"
    scene_file = tmp_path / "paper_mode.yaml"
    scene_file.write_text(text)
    run_cli("plan", scene_file, "-o", tmp_path / "out", "-q")
    scene = heptaplan.load_scene(scene_file)
    assert scene.options.path.optimizer == heptaplan.Optimizer.paper_ga
    result = heptaplan.plan(scene.problem, scene.options)
    assert without_timing(result.to_json()) == without_timing((tmp_path / "out" / "result.json").read_text())


def test_options_built_in_python_equal_the_scene_s(run_cli, tmp_path):
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    options = heptaplan.Options(seed=7)  # the scene's planner section gives the defaults
    assert heptaplan.settings_text(options) == heptaplan.settings_text(scene.options)
    a = heptaplan.plan(scene.problem, options)
    b = heptaplan.plan(scene.problem, scene.options)
    assert without_timing(a.to_json()) == without_timing(b.to_json())


def test_json_round_trip_and_outputs(tmp_path):
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    result = heptaplan.plan(scene.problem, scene.options)
    back = heptaplan.Result.from_json(result.to_json(), scene.problem)
    assert back.to_json() == result.to_json()
    assert heptaplan.verify(scene.problem, back).passed
    heptaplan.write_outputs(tmp_path, result)
    assert heptaplan.read_result(tmp_path / "result.json", scene.problem).to_json() == result.to_json()
    written = heptaplan.write_report(tmp_path, scene.problem, result)
    assert {p.name for p in written} >= {"motion.svg", "joints.svg", "search.svg", "report.html"}
    assert all(p.exists() for p in written)
