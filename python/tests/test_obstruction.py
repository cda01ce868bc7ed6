"""A failed plan's obstruction as plain attributes (tests/test_obstruction.cpp checks the numbers)."""

import os

import heptaplan
from conftest import ROOT


def test_a_failed_plan_says_what_stood_in_the_way():
    scene = heptaplan.load_scene(os.path.join(ROOT, "tests", "scenes", "blocked.yaml"))
    result = heptaplan.plan(scene.problem, scene.options)
    assert result.status == "no_collision_free_path"
    o = result.path.obstruction
    assert isinstance(o, heptaplan.Obstruction)
    assert o.closest is not None and o.closest.dof == 3
    assert o.contacts, "every candidate crosses the wall"
    c = o.contacts[0]
    assert (c.obstacle, c.circle) == (0, False) and 1 <= c.link <= 3
    assert 0 < c.depth < 0.01 and 0 <= c.r <= 1  # the wall is 10 mm thick
    assert [x.depth for x in o.contacts] == sorted((x.depth for x in o.contacts), reverse=True)
    assert any("planner.path: pieces" in a for a in o.advice)
    assert "enters obstacles[0]" in repr(c)


def test_a_success_has_none():
    scene = heptaplan.load_scene(os.path.join(ROOT, "examples", "free_space.yaml"))
    assert heptaplan.plan(scene.problem, scene.options).path.obstruction is None
