"""Piecewise paths in Python: PathPiece, JointPath.from_pieces (validated like result.json),
pieces / piecewise / knots, the one-piece path unchanged, and pieces through pickle,
Trajectory and Result.from_json."""

import json
import os
import pickle

import numpy as np
import pytest
from numpy.polynomial import Polynomial

import heptaplan
from conftest import ROOT, scene_path

KNOTS = (0.37, 0.8)


@pytest.fixture(scope="module")
def planned():
    scene = heptaplan.load_scene(scene_path("paper_case_1"))
    return scene, heptaplan.plan(scene.problem, scene.options)


def cut(rows, knots=KNOTS):
    """The pieces of the one-piece rows between the knots, each re-expressed in its own
    u = (r - begin) / (end - begin) by composing the polynomial with r = begin + (end - begin) u
    (numpy's own algebra, not heptaplan's Hermite construction)."""
    ends = (0.0, *knots, 1.0)
    pieces = []
    for begin, end in zip(ends, ends[1:]):
        r_of_u = Polynomial([begin, end - begin])
        coefficients = [np.pad(Polynomial(row)(r_of_u).coef, (0, 8))[:8] for row in rows]
        pieces.append(heptaplan.PathPiece(begin, end, np.array(coefficients)))
    return pieces


def test_a_one_piece_path_is_one_piece_from_0_to_1(planned):
    path = planned[1].path.path
    assert not path.piecewise and path.knots.shape == (0,) and repr(path) == "JointPath(dof=3)"
    (piece,) = path.pieces
    assert (piece.begin, piece.end) == (0.0, 1.0)
    np.testing.assert_array_equal(piece.coefficients, path.joints)


def test_pieces_evaluate_as_the_path_they_were_cut_from(planned):
    whole = planned[1].path.path
    path = heptaplan.JointPath.from_pieces(cut(whole.joints))
    assert path.piecewise and len(path.pieces) == 3 and repr(path) == "JointPath(dof=3, pieces=3)"
    np.testing.assert_array_equal(path.knots, KNOTS)
    assert [(p.begin, p.end) for p in path.pieces] == [(0.0, 0.37), (0.37, 0.8), (0.8, 1.0)]
    r = np.concatenate([np.linspace(0, 1, 101), KNOTS, np.nextafter(KNOTS, 0)])
    for d in range(4):  # the chain rule: d/dr = d/du / (end - begin)
        want = whole.evaluate(r, d)
        np.testing.assert_allclose(path.evaluate(r, d), want, rtol=0, atol=1e-9 * max(1.0, np.abs(want).max()))
        for k in range(3):
            assert path.peak(k, d) == pytest.approx(whole.peak(k, d), rel=1e-9)
    for k in range(3):
        assert path.range(k) == pytest.approx(whole.range(k), rel=1e-12)


def test_joints_of_a_piecewise_path_is_an_error(planned):
    path = heptaplan.JointPath.from_pieces(cut(planned[1].path.path.joints))
    with pytest.raises(ValueError, match="piecewise path .3 pieces. has no single row per joint; use JointPath.pieces"):
        path.joints


def test_from_pieces_refuses_what_result_json_refuses(planned):
    rows = planned[1].path.path.joints
    good = cut(rows)

    def with_piece(i, begin=None, end=None, coefficients=None):
        pieces = list(good)
        p = pieces[i]
        pieces[i] = heptaplan.PathPiece(p.begin if begin is None else begin, p.end if end is None else end,
                                        p.coefficients if coefficients is None else coefficients)
        return pieces

    jumped = good[1].coefficients.copy()
    jumped[2, 1] += 1e-3  # joint 3's velocity at r = 0.37
    cases = [
        ([], "the path has no pieces"),
        (with_piece(1, begin=0.36), "piece 1 begins at r = 0.36"),
        (with_piece(2, end=0.99), "the last piece ends at r = 0.99, not 1"),
        ([good[0], good[2], good[1]], "piece 1 begins at r = 0.8"),
        (with_piece(1, coefficients=jumped), "at the knot r = 0.37, joint 3's derivative 1 jumps"),
        (with_piece(2, coefficients=good[2].coefficients[:2]), "piece 2 has 2 rows for 3 joints"),
    ]
    for pieces, message in cases:
        with pytest.raises(ValueError, match="JointPath.from_pieces: " + message):
            heptaplan.JointPath.from_pieces(pieces)
    with pytest.raises(ValueError, match=r"shape \(dof, 8\)"):
        heptaplan.PathPiece(0.0, 1.0, np.zeros((3, 7)))


def test_pieces_pickle_and_drive_a_trajectory(planned):
    scene, result = planned
    path = heptaplan.JointPath.from_pieces(cut(result.path.path.joints))
    back = pickle.loads(pickle.dumps(path))
    assert back.piecewise and [(p.begin, p.end) for p in back.pieces] == [(p.begin, p.end) for p in path.pieces]
    for a, b in zip(back.pieces, path.pieces):
        np.testing.assert_array_equal(a.coefficients, b.coefficients)
    piece = pickle.loads(pickle.dumps(path.pieces[1]))
    assert (piece.begin, piece.end) == (0.37, 0.8)
    # A one-piece path pickles as it always did: its coefficients.
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(result.path.path)).joints, result.path.path.joints)

    T = result.trajectory.duration
    trajectory = heptaplan.Trajectory(scene.problem.robot, path, T)
    t = np.linspace(0, T, 1001)
    np.testing.assert_allclose(trajectory.sample(t).torque, result.trajectory.sample(t).torque, rtol=0, atol=1e-9)


def piecewise_document(result):
    document = json.loads(result.to_json())
    rows = document["path"].pop("coefficients")
    document["path"]["pieces"] = [{"r": [p.begin, p.end], "coefficients": p.coefficients.tolist()} for p in cut(rows)]
    return document, rows


def test_a_piecewise_result_reads_from_json(planned):
    scene, result = planned
    document, rows = piecewise_document(result)
    back = heptaplan.Result.from_json(json.dumps(document), scene.problem)
    assert back.path.path.piecewise and back.trajectory.path.piecewise
    np.testing.assert_array_equal(back.path.path.knots, KNOTS)
    assert json.loads(back.to_json())["path"]["pieces"] == document["path"]["pieces"]
    document["path"]["coefficients"] = rows
    with pytest.raises(heptaplan.ResultError, match="path.pieces: given together with path.coefficients"):
        heptaplan.Result.from_json(json.dumps(document), scene.problem)


def test_the_matplotlib_figures_mark_the_knots(planned):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import heptaplan.plot

    scene, result = planned
    back = heptaplan.Result.from_json(json.dumps(piecewise_document(result)[0]), scene.problem)
    T = back.trajectory.duration
    figure = heptaplan.plot.joints(back)
    for ax in figure.axes:
        knots = [line for line in ax.lines if line.get_gid() == "knot"]
        assert [line.get_xdata()[0] for line in knots] == pytest.approx([r * T for r in KNOTS], rel=1e-12)
    assert [t.get_text() for t in figure.axes[0].get_legend().get_texts()].count("knot") == 1
    motion = heptaplan.plot.motion(scene.problem, back).axes[0]
    assert len([line for line in motion.lines if line.get_gid() == "arm-knot"]) == 2 * 3
    tip = heptaplan.joint_positions(scene.problem.robot, result.path.path.evaluate(np.array(KNOTS)))[:, -1]
    ends = [line.get_xydata()[1] for line in motion.lines if line.get_gid() == "arm-knot"][2::3]
    np.testing.assert_allclose(ends, tip, atol=1e-12)
    # A one-piece result has none.
    one = heptaplan.plot.joints(result)
    assert not [line for ax in one.axes for line in ax.lines if line.get_gid() == "knot"]
    assert "knot" not in [t.get_text() for t in one.axes[0].get_legend().get_texts()]
    assert not [line for line in heptaplan.plot.motion(scene.problem, result).axes[0].lines
                if line.get_gid() == "arm-knot"]


def test_path_family_option_plans_pieces_where_one_polynomial_fails():
    scene = heptaplan.load_scene(os.path.join(ROOT, "tests", "scenes", "winding.yaml"))
    assert scene.options.path.family == heptaplan.PathFamily.auto
    scene.options.path.family = "single"
    assert not heptaplan.plan(scene.problem, scene.options).success
    scene.options.path.family = heptaplan.PathFamily.auto
    result = heptaplan.plan(scene.problem, scene.options)
    assert result.success
    assert result.path.path.piecewise
    with pytest.raises(ValueError):
        scene.options.path.family = "spline"
