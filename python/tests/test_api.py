"""The API feels like Python: values from lists, dicts and arrays, enums as str, pickling, help."""

import importlib
import json
import os
import pathlib
import pickle
import subprocess
import sys

import numpy as np
import pytest

import heptaplan
from conftest import ROOT, scene_path

LINK = dict(length=0.3, mass=3, max_velocity=3, max_acceleration=8, max_jerk=10, max_torque=30)


def test_a_problem_from_python_values_plans():
    problem = heptaplan.Problem(
        name="in-python",
        robot=heptaplan.Robot(links=[heptaplan.Link(**LINK), LINK], gravity=np.array([0.0, -9.81])),
        world={"circles": [heptaplan.Circle([0.05, 0.66], 0.05)], "polygons": [np.array([[0.45, 0.45], [0.6, 0.45], [0.6, 0.6]])]},
        start=np.array([0.2, 0.6]), goal=(2.4, 0.5))
    assert problem.robot.dof == 2 and problem.robot.links[1].inertia == LINK["mass"] * 0.3 * 0.3 / 12  # a rod
    result = heptaplan.plan(problem, seed=3)
    assert result.success and result.problem == "in-python"
    assert heptaplan.verify(problem, result).passed


def test_nested_fields_change_in_place_and_lists_are_copies():
    options = heptaplan.Options()
    options.path.optimizer = "cmaes"
    options.duration.range = [1, 50]
    assert options.path.optimizer is heptaplan.Optimizer.cmaes and options.duration.range == (1.0, 50.0)
    robot = heptaplan.Robot(links=[LINK])
    assert isinstance(robot.links, tuple)  # a copy: assign a new list to change the links
    robot.links = list(robot.links) + [LINK]
    assert robot.dof == 2


def test_enums_are_str():
    assert heptaplan.Optimizer.paper_ga == "paper-ga" and str(heptaplan.Status.success) == "success"
    assert [e.value for e in heptaplan.DurationSearch] == ["ga", "exact"]
    assert heptaplan.Options(duration={"search": heptaplan.DurationSearch.ga}).duration.search == "ga"
    assert [e.value for e in heptaplan.Objective] == ["length", "time"]
    assert heptaplan.Options().objective is heptaplan.Objective.length


def test_objective_time_is_never_slower_than_length():
    scene = heptaplan.load_scene(scene_path("free_space"))
    length = heptaplan.plan(scene.problem, scene.options)
    scene.options.objective = "time"
    time = heptaplan.plan(scene.problem, scene.options)
    assert time.success and time.trajectory.duration < length.trajectory.duration
    assert length.path.history_unit == "start" and 0 < length.path.escape_evaluations <= length.path.evaluations
    scene.options.duration.search = "ga"
    with pytest.raises(ValueError, match="objective time needs the exact duration search"):
        heptaplan.plan(scene.problem, scene.options)


def test_scenes_from_paths_and_text():
    scene = heptaplan.load_scene(pathlib.Path(scene_path("paper_case_1")))
    assert scene.problem.name == "paper-case-1" and scene.options.seed == 7
    document = {"robot": {"links": [LINK, LINK]}, "start": {"joints": [0.3, 1.2]}, "goal": {"joints": [2.1, 0.6]}}
    from_text = heptaplan.parse_scene(json.dumps(document), "two.json")
    assert from_text.problem.name == "two" and from_text.problem.robot.dof == 2


def test_plain_data_pickles_and_copies():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    back = pickle.loads(pickle.dumps(scene))
    assert repr(back) == repr(scene)
    assert type(back.problem).__module__ == "heptaplan" and "Problem(name='paper-case-1'" in repr(scene.problem)
    result = heptaplan.plan(back.problem, back.options)
    path = pickle.loads(pickle.dumps(result.path.path))
    np.testing.assert_array_equal(path.joints, result.path.path.joints)


def test_kinematics_and_clearance():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    robot, world = scene.problem.robot, scene.problem.world
    p = heptaplan.joint_positions(robot, scene.problem.start)
    assert p.shape == (4, 2) and np.allclose(p[0], 0)
    tip = p[-1]
    theta = heptaplan.inverse_kinematics(robot, tip, sum(scene.problem.start), "down"
                                         if np.sin(scene.problem.start[1]) > 0 else "up")
    np.testing.assert_allclose(theta, scene.problem.start, atol=1e-9)
    assert heptaplan.arm_clearance(robot, world, scene.problem.start) > 0
    assert not heptaplan.arm_collides(robot, world, scene.problem.start)
    assert heptaplan.link_clearances(robot, world, scene.problem.start).shape == (3,)


def test_help_and_the_lazy_submodules():
    assert "Releases the GIL" in heptaplan.plan.__doc__
    assert "shape" in heptaplan.Trajectory.sample.__doc__
    importlib.import_module("heptaplan.study")  # the module, imported by name, leaves heptaplan.study the function

    assert callable(heptaplan.study)
    assert heptaplan.study(scene_path("free_space"), [1], progress=False)[0]["status"] == "success"
    done = subprocess.run([sys.executable, "-c", "import heptaplan, sys; heptaplan.plot; "
                           "print('matplotlib' in sys.modules)"], capture_output=True, text=True, cwd=ROOT)
    assert done.stdout.strip() == "True"
    done = subprocess.run([sys.executable, "-c", "import heptaplan, sys; print('matplotlib' in sys.modules)"],
                          capture_output=True, text=True, cwd=ROOT)
    assert done.stdout.strip() == "False"  # import heptaplan stays quick


def test_every_name_has_a_stub_and_a_docstring():
    stub = open(os.path.join(os.path.dirname(heptaplan.__file__), "_heptaplan.pyi")).read()
    public = [n for n in dir(heptaplan._heptaplan) if not n.startswith("_")]
    assert [n for n in public if f"def {n}(" not in stub and f"class {n}" not in stub] == []
    undocumented = [n for n in public if not (getattr(heptaplan, n).__doc__ or "").strip()]
    assert undocumented == []
