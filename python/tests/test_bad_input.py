"""Bad input from Python raises a clear exception, never crashes, and writes nothing."""

import math
import os
import re

import numpy as np
import pytest

import heptaplan
from conftest import ROOT, scene_path

LINK = dict(length=0.3, mass=3, max_velocity=3, max_acceleration=8, max_jerk=10, max_torque=30)


def problem(**changes):
    fields = dict(name="two", robot={"links": [LINK, LINK]}, start=[0.3, 1.2], goal=[2.1, 0.6])
    fields.update(changes)
    return heptaplan.Problem(**fields)


@pytest.mark.parametrize("build,message", [
    (lambda: heptaplan.Link(length="long"), "Link.length: expected a number, got str"),
    (lambda: heptaplan.Link(length=True), "Link.length: expected a number, got bool"),
    (lambda: heptaplan.Link(length=[0.3]), "Link.length: expected a number, got list"),
    (lambda: problem(start="0.3 1.2"), "Problem.start: expected numbers, got str"),
    (lambda: problem(start=[0.3, "x"]), "Problem.start"),
    (lambda: problem(robot=[LINK]), "Problem.robot: expected a Robot or a dict, got list"),
    (lambda: heptaplan.Robot(links=[1, 2]), "Robot.links[0]: expected a Link or a dict, got int"),
    (lambda: heptaplan.Options(samples=100.5), "Options.samples: expected an integer, got float"),
    (lambda: heptaplan.Options(path={"optimizer": 3}), "PathOptions.optimizer: expected one of"),
    (lambda: heptaplan.Options(seed="7"), "Options.seed: expected an integer, got str"),
    (lambda: heptaplan.Link(lenght=0.3), "Link() got an unexpected keyword argument 'lenght'"),
    (lambda: heptaplan.Circle([0, 0], 0.1, 3), "at most 2 positional arguments"),
    (lambda: heptaplan.plan("examples/paper_case_1.yaml"), "incompatible function arguments"),
    (lambda: heptaplan.plan(problem(), options={"seed": 1}), "incompatible function arguments"),
])
def test_wrong_types_raise_type_error(build, message):
    with pytest.raises(TypeError, match=re.escape(message)):
        build()


@pytest.mark.parametrize("build,message", [
    (lambda: heptaplan.Link(length=math.nan), "Link.length: must be a finite number, got nan"),
    (lambda: heptaplan.Link(max_torque=np.inf), "Link.max_torque: must be a finite number"),
    (lambda: problem(start=[0.3, np.nan]), "Problem.start: must be finite numbers, got nan at flat index 1"),
    (lambda: heptaplan.Circle(center=[0, math.nan], radius=1), "Circle.center: must be finite"),
    (lambda: heptaplan.Options(time_limit=math.inf), "Options.time_limit: must be a finite number"),
    (lambda: heptaplan.Options(path={"coefficients": (0, math.nan)}), "PathOptions.coefficients"),
])
def test_nan_and_infinity_raise_value_error(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_nan_times_raise_value_error():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    trajectory = heptaplan.plan(scene.problem, scene.options).trajectory
    with pytest.raises(ValueError, match="Trajectory.sample: t: must be finite"):
        trajectory.sample(np.array([0.0, np.nan]))
    with pytest.raises(ValueError, match="Trajectory.state: t: must be a finite"):
        trajectory.state(math.nan)


@pytest.mark.parametrize("build,message", [
    (lambda: heptaplan.plan(problem(start=[0.3])), r"Problem.start: expected 2 joint angles \(one per link\), got 1"),
    (lambda: heptaplan.plan(problem(goal=[0.1, 0.2, 0.3])), "Problem.goal: expected 2 joint angles"),
    (lambda: heptaplan.plan(problem(robot={"links": []}, start=[], goal=[])), "Problem.robot.links: needs at least one link"),
    (lambda: heptaplan.Robot(base=[0, 0, 0]), r"Robot.base: expected a point \[x, y\], got shape \(3,\)"),
    (lambda: heptaplan.Polygon([[0, 0, 0], [1, 0, 0]]), r"shape \(n, 2\), got shape \(2, 3\)"),
    (lambda: problem(start=[[0.3, 1.2]]), "Problem.start: expected a 1-D list"),
    (lambda: heptaplan.Options(path={"coefficients": (1, 2, 3)}), "expected a range"),
    (lambda: heptaplan.JointPath(np.zeros((2, 7))), r"shape \(dof, 8\)"),
])
def test_wrong_lengths_raise_value_error(build, message):
    with pytest.raises(ValueError, match=message):
        build()


@pytest.mark.parametrize("problem_changes,options,message", [
    ({"robot": {"links": [dict(LINK, length=-0.3), LINK]}}, {}, r"Problem.robot.links\[0\].length: must be > 0, got -0.3"),
    ({"start": [7.0, 1.2]}, {}, r"Problem.start\[0\]: 7 is outside the joint limits \[0, 6.28319\]"),
    ({"world": {"polygons": [[[0, 0], [1, 1], [2, 2]]]}}, {}, r"Problem.world.polygons\[0\]: not a simple polygon"),
    ({"world": {"circles": [{"center": [1, 1], "radius": 0}]}}, {}, r"circles\[0\].radius: must be > 0"),
    ({}, {"ga": {"population": 1}}, r"Options.ga.population: must be an integer in \[2, 100000\], got 1"),
    ({}, {"samples": 2}, "Options.samples"),
    ({}, {"time_limit": 0}, "Options.time_limit: must be > 0"),
    ({}, {"ga": {"selection_rate": 0.01}}, "Options.ga.selection_rate: keeps 0.2 of 20"),
    ({}, {"path": {"lanes": 0}}, "Options.path.lanes"),
])
def test_values_a_scene_file_refuses_raise_value_error(problem_changes, options, message):
    with pytest.raises(ValueError, match=message):
        heptaplan.plan(problem(**problem_changes), heptaplan.Options(**options))


def test_unknown_names_and_seeds():
    with pytest.raises(ValueError, match="Optimizer must be one of 'paper-ga', 'cmaes', 'sade', 'de', 'pso', 'structured', got 'ga'"):
        heptaplan.Options(path={"optimizer": "ga"})
    with pytest.raises(ValueError, match="plan: seed: must be an integer in"):
        heptaplan.plan(problem(), seed=-1)
    with pytest.raises(ValueError, match="plan: seed"):
        heptaplan.plan(problem(), seed=2**64)


def test_a_missing_file_raises_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError) as caught:
        heptaplan.load_scene(tmp_path / "nowhere.yaml")
    assert caught.value.filename == str(tmp_path / "nowhere.yaml")
    with pytest.raises(heptaplan.ResultError, match="cannot read"):
        heptaplan.read_result(tmp_path / "result.json", problem())
    assert list(tmp_path.iterdir()) == []


BAD_SCENES = [
    ("robot.links[1].length", "    - {length: 0.30, mass: 3.0,", "    - {length: -0.30, mass: 3.0,", 1),
    ("start.joints", "start: {joints: [0.3, 1.2, 0.8]}", "start: {joints: [0.3, 1.2]}", 0),
    ("planner.population", "  population: 20", "  population: 1", 0),
    ("planner.optimizr", "  population: 20", "  optimizr: sade", 0),
]


@pytest.mark.parametrize("key,old,new,occurrence", BAD_SCENES)
def test_a_bad_scene_raises_scene_error_with_the_cli_s_message(tmp_path, run_cli, key, old, new, occurrence):
    text = open(scene_path("paper_case_1")).read()
    at = -1
    for _ in range(occurrence + 1):
        at = text.index(old, at + 1)
    scene = tmp_path / "bad.yaml"
    scene.write_text(text[:at] + new + text[at + len(old):])
    done = run_cli("plan", scene, "-o", tmp_path / "cli", "-q", check=False)
    assert done.returncode == 2
    with pytest.raises(heptaplan.SceneError) as caught:
        heptaplan.load_scene(scene)
    assert isinstance(caught.value, ValueError)
    message = str(caught.value)
    assert done.stderr == f"heptaplan: {message}\n"
    assert message.startswith(f"{scene}:") and f": {key}: " in message  # FILE:LINE: KEY: problem
    assert int(message.split(":")[1]) > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]  # nothing written, by either


def test_bad_result_text_raises_result_error():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    with pytest.raises(heptaplan.ResultError, match="not valid JSON"):
        heptaplan.Result.from_json("{", scene.problem)
    result = heptaplan.plan(scene.problem, scene.options)
    other = heptaplan.load_scene(scene_path("five_links")).problem
    with pytest.raises(heptaplan.ResultError):
        heptaplan.Result.from_json(result.to_json(), other)
    with pytest.raises(ValueError, match="the result is of another problem"):
        heptaplan.verify(other, result)
    with pytest.raises(ValueError, match="the result is of another problem"):
        heptaplan.write_report(os.path.join(ROOT, "out", "never"), other, result)
    assert not os.path.exists(os.path.join(ROOT, "out", "never"))


def test_joint_path_indices_are_checked():
    path = heptaplan.JointPath(np.zeros((2, 8)))
    with pytest.raises(IndexError):
        path.value(2, 0.5)
    with pytest.raises(ValueError, match="derivative"):
        path.peak(0, 8)
    with pytest.raises(ValueError):
        heptaplan.Trajectory(heptaplan.Robot(links=[LINK]), path, 1.0)
    with pytest.raises(ValueError, match="duration must be positive"):
        heptaplan.Trajectory(heptaplan.Robot(links=[LINK, LINK]), path, 0.0)


HOSTILE = r'''
import math, numpy as np, heptaplan as h
link = dict(length=0.3, mass=3, max_velocity=3, max_acceleration=8, max_jerk=10, max_torque=30)
good = h.Problem(robot={"links": [link, link]}, start=[0.3, 1.2], goal=[2.1, 0.6])
values = [None, "", "x", b"x", 0, -1, 2**70, -2**70, 1.5, math.nan, math.inf, True, [], [1], [[1, 2]], [1, "a"],
          {}, {"a": 1}, object(), np.zeros((0, 2)), np.zeros((2, 2, 2)), np.array(["a"]), np.array([1 + 2j]),
          np.full(3, np.nan), h.Link(), h.Robot(), h.Options(), good]
calls = [
    lambda v: h.Link(length=v), lambda v: h.Robot(links=v), lambda v: h.Robot(base=v), lambda v: h.Polygon(v),
    lambda v: h.World(polygons=v), lambda v: h.World(circles=[v]), lambda v: h.Problem(start=v),
    lambda v: h.Problem(robot=v), lambda v: h.Problem(via=v), lambda v: h.Problem(via=[v]),
    lambda v: h.plan(h.Problem(robot=good.robot, start=good.start, goal=good.goal, via=[v])), lambda v: h.Options(seed=v), lambda v: h.Options(path=v),
    lambda v: h.Options(duration={"range": v}), lambda v: h.plan(v), lambda v: h.plan(good, v),
    lambda v: h.plan(good, seed=v), lambda v: h.load_scene(v), lambda v: h.parse_scene(v),
    lambda v: h.JointPath(v), lambda v: h.JointPath.from_pieces(v), lambda v: h.JointPath.from_pieces([v]),
    lambda v: h.PathPiece(v, 1.0, np.zeros((1, 8))), lambda v: h.PathPiece(0.0, 1.0, v),
    lambda v: h.JointPath.__new__(h.JointPath).__setstate__(v), lambda v: h.joint_positions(good.robot, v), lambda v: h.arm_clearance(good.robot, h.World(), v),
    lambda v: h.inverse_kinematics(h.Robot(links=[link] * 3), v, 0.0), lambda v: h.Result.from_json(v, good),
    lambda v: h.study_csv_header(v), lambda v: h.trajectory_csv(v), lambda v: h.verify(good, v),
]
r = h.plan(good, seed=1)
calls += [lambda v: r.trajectory.sample(v), lambda v: r.trajectory.state(v), lambda v: r.path.path.evaluate(v),
          lambda v: h.Trajectory(good.robot, r.path.path, v), lambda v: h.write_report(v, good, r)]
for p in (h.Problem(), h.Problem(robot={"links": [link]}, start=[1], goal=[2]), h.Problem(robot={"links": [{}]}, start=[0], goal=[0])):
    for f in (lambda: h.plan(p), lambda: h.verify(p, r), lambda: h.report_html(p, r), lambda: h.Result.from_json(r.to_json(), p)):
        try: f()
        except Exception: pass
refused = 0
for call in calls:
    for v in values:
        try: call(v)
        except (TypeError, ValueError, IndexError, OSError, OverflowError): refused += 1
print(refused)
'''


def test_hostile_values_never_crash_the_interpreter(tmp_path):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", HOSTILE], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert int(done.stdout) > 500
