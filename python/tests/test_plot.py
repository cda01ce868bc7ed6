"""heptaplan.plot draws the panels of joints.svg and motion.svg with Matplotlib."""

import matplotlib

matplotlib.use("Agg")

import pytest

import heptaplan
import heptaplan.plot
from conftest import scene_path


@pytest.fixture(scope="module")
def planned():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    return scene.problem, heptaplan.plan(scene.problem, scene.options)


def test_joints_has_five_panels_with_dashed_limits(planned, tmp_path):
    problem, result = planned
    figure = heptaplan.plot.joints(result)
    assert isinstance(figure, matplotlib.figure.Figure) and len(figure.axes) == 5
    for ax in figure.axes:
        dashed = [line for line in ax.lines if line.get_linestyle() not in ("-", "None")]
        assert len(dashed) == 2 * problem.robot.dof and len(ax.lines) == 3 * problem.robot.dof
    assert "within it" in figure.axes[3].get_title(loc="right")  # the jerk of joint 1 sets T
    figure.savefig(tmp_path / "joints.png")
    assert (tmp_path / "joints.png").stat().st_size > 10_000


def test_motion_draws_ten_arms_among_the_obstacles(planned, tmp_path):
    problem, result = planned
    figure = heptaplan.plot.motion(problem, result)
    ax = figure.axes[0]
    assert len(ax.patches) == len(problem.world.polygons) + len(problem.world.circles)
    arms = [line for line in ax.lines if line.get_solid_capstyle() == "round" and len(line.get_xdata()) == 2]
    assert len(arms) == 10 * problem.robot.dof
    assert ax.get_aspect() == 1.0
    figure.savefig(tmp_path / "motion.png")


def test_without_a_path_motion_shows_start_and_goal():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    options = heptaplan.Options(path={"optimizer": "paper-ga"}, duration={"search": "ga"})
    result = heptaplan.plan(scene.problem, options, seed=1)  # the paper's GA fails on seed 1
    assert result.status == "no_collision_free_path"
    ax = heptaplan.plot.motion(scene.problem, result).axes[0]
    assert "no collision-free path" in ax.get_title(loc="left")
    with pytest.raises(ValueError, match="no trajectory"):
        heptaplan.plot.joints(result)


def test_draws_into_given_axes(planned):
    import matplotlib.pyplot as plt

    problem, result = planned
    fig, ax = plt.subplots()
    assert heptaplan.plot.motion(problem, result, ax=ax) is fig


def test_the_example_script_saves_both_figures(tmp_path):
    import os
    import subprocess
    import sys

    from conftest import EXAMPLES

    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, "python", "01_plan_paper_case_1.py"), str(tmp_path)],
                          capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert "verified: True" in done.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["joints.png", "motion.png"]
