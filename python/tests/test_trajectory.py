"""Trajectory.sample gives, as arrays, what Trajectory.state gives at each time."""

import numpy as np
import pytest

import heptaplan
from conftest import scene_path

QUANTITIES = ("angle", "velocity", "acceleration", "jerk", "torque", "tip")


@pytest.fixture(scope="module")
def trajectory():
    scene = heptaplan.load_scene(scene_path("vertical_plane"))  # gravity: the torques are not ~0
    return heptaplan.plan(scene.problem, scene.options).trajectory


def test_sample_equals_state_at_each_time(trajectory):
    T = trajectory.duration
    t = np.array([-1.0, 0.0, 0.013, 0.25 * T, T / 3, 0.5 * T, 0.999 * T, T, T + 2.0])
    s = trajectory.sample(t)
    assert s.time.shape == (len(t),) and s.tip.shape == (len(t), 2)
    for q in QUANTITIES[:-1]:
        assert getattr(s, q).shape == (len(t), trajectory.dof)
    for i, ti in enumerate(t):
        state = trajectory.state(ti)
        assert s.time[i] == state.time
        for q in QUANTITIES:
            np.testing.assert_array_equal(getattr(s, q)[i], getattr(state, q))


def test_sample_keeps_the_shape_of_t(trajectory):
    grid = np.linspace(0, trajectory.duration, 12).reshape(3, 4)
    s = trajectory.sample(grid)
    assert s.angle.shape == (3, 4, trajectory.dof) and s.tip.shape == (3, 4, 2)
    np.testing.assert_array_equal(s.angle[1, 2], trajectory.state(grid[1, 2]).angle)
    scalar = trajectory.sample(0.5)
    assert scalar.angle.shape == (trajectory.dof,) and scalar.time.shape == ()
    assert trajectory.sample([]).angle.shape == (0, trajectory.dof)
    assert trajectory.sample([0, 1]).angle.dtype == np.float64  # integers are times too


def test_sampled_velocity_is_the_derivative_of_the_angle(trajectory):
    t = np.linspace(0, trajectory.duration, 20001)
    s = trajectory.sample(t)
    np.testing.assert_allclose(np.gradient(s.angle, t, axis=0)[1:-1], s.velocity[1:-1], atol=1e-6)
    tips = heptaplan.joint_positions(trajectory.robot, s.angle)[..., -1, :]
    np.testing.assert_allclose(tips, s.tip, atol=1e-12)


def test_the_ends_and_the_joint_path(trajectory):
    path = trajectory.path
    assert path.joints.shape == (trajectory.dof, 8)
    r = np.linspace(0, 1, 7)
    values = path.evaluate(r, 1)
    assert values.shape == (7, trajectory.dof)
    assert values[3, 1] == path.value(1, r[3], 1)
    np.testing.assert_allclose(trajectory.sample(0.0).velocity, 0, atol=1e-12)
    lo, hi = path.range(0)
    assert lo <= trajectory.sample(r * trajectory.duration).angle[:, 0].min() + 1e-12
    same = heptaplan.Trajectory(trajectory.robot, heptaplan.JointPath(path.joints), trajectory.duration)
    np.testing.assert_array_equal(same.sample(r).torque, trajectory.sample(r).torque)
    csv = heptaplan.trajectory_csv(trajectory, rows=11)
    assert len(csv.splitlines()) == 12


def test_peaks_and_certificates_are_attributes():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    r = heptaplan.plan(scene.problem, scene.options)
    assert r.status == heptaplan.Status.success == "success" and r.success
    assert r.duration.peak.jerk.shape == (3,) and r.duration.peak.jerk[0] == pytest.approx(10.0, rel=1e-6)
    assert r.certificates.clearance > 0 and r.certificates.torque and r.certificates.intervals > 0
    assert r.certificates.tolerance == 1e-4  # 1e-6 in the paper mode
    assert r.path.escape_generation >= 1 and r.path.evolved.genes.shape == (6,)
    lo, hi = r.duration.feasible
    assert lo == pytest.approx(r.trajectory.duration) and hi > lo
    assert r.timing.total_seconds > 0 and not r.time_limit_reached
    v = heptaplan.verify(scene.problem, r)
    assert v.passed and all(c.passed for c in v.checks) and v.checks[0].relation in ("<=", ">=", ">")
