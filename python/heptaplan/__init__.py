"""heptaplan: smooth, certified point-to-point motions for planar robot arms, from Python.

The C++ API, with Python values::

    import heptaplan, numpy as np
    scene = heptaplan.load_scene("examples/paper_case_1.yaml")
    result = heptaplan.plan(scene.problem, scene.options, seed=7)
    if result.success:
        t = np.linspace(0, result.trajectory.duration, 200)
        s = result.trajectory.sample(t)          # s.angle, s.velocity, ... shape (200, dof)
        heptaplan.verify(scene.problem, result).passed

Problems built in code take lists, dicts and NumPy arrays::

    link = dict(length=0.3, mass=3, max_velocity=3, max_acceleration=8, max_jerk=10, max_torque=30)
    problem = heptaplan.Problem(robot={"links": [link, link]}, start=[0.3, 1.2], goal=[2.1, 0.6])

Figures: heptaplan.plot (Matplotlib). Studies of scenes x seeds, in-process or on a
dask.distributed cluster: heptaplan.study (``python3 -m heptaplan.study`` from a shell).
"""

import importlib as _importlib
from typing import TYPE_CHECKING as _TYPE_CHECKING

from ._heptaplan import (
    Check,
    Certificates,
    Circle,
    Contact,
    DurationOptions,
    DurationReport,
    DurationSearch,
    Elbow,
    GeneticOptions,
    Individual,
    JointExcursion,
    JointPath,
    Link,
    Objective,
    Obstruction,
    Optimizer,
    Options,
    PathFamily,
    PathOptions,
    PathPiece,
    PathReport,
    Peaks,
    Polygon,
    Problem,
    Result,
    ResultError,
    Robot,
    Samples,
    Scene,
    SceneError,
    State,
    Status,
    Timings,
    Trajectory,
    Verification,
    World,
    __version__,
    arm_clearance,
    arm_collides,
    from_json,
    inverse_kinematics,
    joint_positions,
    link_clearances,
    load_scene,
    parse_scene,
    plan,
    polygon_defect,
    read_result,
    report_html,
    settings_text,
    study_csv_header,
    study_csv_row,
    study_svg,
    study_table,
    to_json,
    trajectory_csv,
    verify,
    write_outputs,
    write_report,
)

if _TYPE_CHECKING:  # what __getattr__ below loads on first use, for type checkers and IDEs
    from . import plot
    from .study import study

__all__ = [name for name in dir() if not name.startswith("_")] + ["plot", "study", "__version__"]


def _present_as_heptaplan():
    # The module's classes say heptaplan.X (in reprs, help and pickles), where users import them.
    for name in __all__:
        value = globals().get(name)
        if getattr(value, "__module__", None) == "heptaplan._heptaplan":
            try:
                value.__module__ = __name__
            except (AttributeError, TypeError):
                pass


_present_as_heptaplan()


def __getattr__(name):
    # heptaplan.plot and heptaplan.study load on first use: Matplotlib and dask are slow to
    # import and optional, and `python3 -m heptaplan.study` must find its module not yet loaded.
    if name == "plot":
        return _importlib.import_module(__name__ + ".plot")
    if name == "study":
        function = _importlib.import_module(__name__ + ".study").study
        globals()["study"] = function  # over the submodule the import has just bound
        return function
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
