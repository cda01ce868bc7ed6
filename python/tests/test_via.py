"""Problem.via from Python: set from lists or arrays, read back as copies, pickled; a plan through
a via point passes through it at a knot of a path of pieces, as the CLI's plan of the same
scene does; a bad via point raises ValueError naming Problem.via[i]."""

import json
import pickle

import numpy as np
import pytest

import heptaplan
from conftest import scene_path

# Paper case 1's own path (seed 7) passes near here at r = 0.4: free, and off the straight line.
VIA = [0.69, 1.09, 1.14]


@pytest.fixture()
def scene():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    scene.problem.via = [VIA]
    return scene


def test_via_reads_back_as_given_from_lists_and_arrays():
    problem = heptaplan.Problem(robot={"links": [{}] * 3}, via=[[1.0, 1.0, 1.0], np.array([1.5, 0.8, 1.2])])
    via = problem.via
    assert isinstance(via, tuple) and len(via) == 2
    np.testing.assert_array_equal(via[1], [1.5, 0.8, 1.2])
    via[0][0] = 9.0  # a copy: the problem is unchanged
    assert problem.via[0][0] == 1.0
    problem.via = np.array([[0.1, 0.2, 0.3]])  # a 2-D array is a list of its rows
    assert [list(v) for v in problem.via] == [[0.1, 0.2, 0.3]]
    assert heptaplan.Problem().via == ()
    problem.via = []
    assert problem.via == ()


def test_via_pickles_and_reprs_as_its_constructor(scene):
    back = pickle.loads(pickle.dumps(scene.problem))
    assert [list(v) for v in back.via] == [VIA]
    assert repr(back).endswith(f"via=({VIA!r},))")
    assert repr(eval(repr(back), vars(heptaplan))) == repr(back)  # valid input, as for every plain struct


def test_a_plan_passes_through_its_via_point_at_a_knot(scene):
    result = heptaplan.plan(scene.problem, scene.options)
    assert result.success and result.path.family == heptaplan.PathFamily.pieces == "pieces"
    path = result.path.path
    assert path.piecewise and len(path.knots) >= 1
    at_knots = path.evaluate(path.knots)
    assert np.abs(at_knots - VIA).max(axis=1).min() < 1e-9
    assert heptaplan.verify(scene.problem, result).passed
    # Without the via point the same scene plans one polynomial, which does not pass through it.
    alone = heptaplan.plan(heptaplan.load_scene(scene_path("paper_case_1")).problem, scene.options)
    assert alone.path.family == "single" and not alone.path.path.piecewise
    # Via points plan pieces at once: no one-polynomial try before them.
    assert result.path.single_evaluations == 0 and not result.path.single_cut_short
    assert result.path.waypoint_failure == ""


def test_the_plan_equals_the_cli_s(tmp_path, run_cli, scene):
    text = open(scene_path("paper_case_1")).read()
    text = text.replace("goal:", f"via:\n  - {{joints: {VIA}}}\ngoal:", 1)
    scene_file = tmp_path / "via.yaml"
    scene_file.write_text(text)
    run_cli("plan", scene_file, "-o", tmp_path / "out", "-q")
    loaded = heptaplan.load_scene(scene_file)
    assert [list(v) for v in loaded.problem.via] == [VIA]
    cli = json.loads((tmp_path / "out" / "result.json").read_text())
    mine = json.loads(heptaplan.plan(scene.problem, scene.options).to_json())
    del cli["timing"], mine["timing"]
    assert cli["path"]["family"] == "pieces" and mine == cli


@pytest.mark.parametrize("via,message", [
    ([VIA, [1.0, 1.0]], r"Problem.via\[1\]: expected 3 joint angles \(one per link\), got 2"),
    ([[1.0, 7.0, 1.0]], r"Problem.via\[0\]\[1\]: 7 is outside the joint limits \[0, 6.28319\]"),
    ([VIA, VIA, [1.5707963, 0.0, 0.0]], r"Problem.via\[2\]: the arm collides with an obstacle"),
])
def test_a_bad_via_point_raises_value_error_naming_it(scene, via, message):
    scene.problem.via = via
    with pytest.raises(ValueError, match=message):
        heptaplan.plan(scene.problem, scene.options)
    with pytest.raises(ValueError, match=message):
        scene.problem.check()


def test_via_points_with_one_polynomial_raise_value_error(scene):
    scene.options.path.family = "single"
    with pytest.raises(ValueError, match="Options.path.family: 'single' cannot pass through Problem.via"):
        heptaplan.plan(scene.problem, scene.options)
    scene.options.path.family = "auto"
    scene.options.path.optimizer = "paper-ga"
    with pytest.raises(ValueError, match="Options.path.optimizer: 'paper-ga' plans one polynomial"):
        heptaplan.plan(scene.problem, scene.options)
    scene.options.path.family = "pieces"  # the chain, whatever the optimizer
    assert heptaplan.plan(scene.problem, scene.options).path.family == "pieces"


@pytest.mark.parametrize("via,error,message", [
    ("1 2 3", TypeError, "Problem.via: expected a list of configurations, got str"),
    (3, TypeError, "Problem.via: expected a list of configurations, got int"),
    ([[1, "x", 2]], TypeError, r"Problem.via\[0\]: expected numbers"),
    ([VIA, [1, np.nan, 2]], ValueError, r"Problem.via\[1\]: must be finite numbers, got nan at flat index 1"),
    ([[[1, 2, 3]]], ValueError, r"Problem.via\[0\]: expected a 1-D list"),
])
def test_setting_a_malformed_via_raises_naming_it(via, error, message):
    with pytest.raises(error, match=message):
        heptaplan.Problem(via=via)
