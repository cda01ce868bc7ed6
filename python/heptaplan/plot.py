"""Matplotlib figures of a plan: what joints.svg and motion.svg draw.

``joints(result)``: angle, velocity, acceleration, jerk and torque of every joint against time,
five stacked panels with every limit dashed. ``motion(problem, result)``: the arm at ten
instants among the obstacles, with the end-effector path. Each returns its Figure (made with
pyplot, so ``plt.show()`` shows it), or draws into the axes it is given.
"""

import numpy as np
from matplotlib import patches
from matplotlib.lines import Line2D

from ._heptaplan import joint_positions

__all__ = ["joints", "motion", "JOINT_COLORS"]

# Okabe & Ito's colour-blind-safe palette, joint 1 first, as the SVG figures use it.
JOINT_COLORS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442"]
_MUTED, _INK = "#666666", "#222222"
_OBSTACLE_FILL, _OBSTACLE_EDGE, _TRACE = "#c9c9c9", "#808080", "#E69F00"
_LIGHT, _DARK = np.array([0x9d, 0xba, 0xd6]) / 255, np.array([0x0b, 0x30, 0x50]) / 255  # the arm at start, at goal
_SAMPLES, _INSTANTS = 241, 10
_KNOT_ARM = "#CC79A7"  # the arm where two pieces of a piecewise path meet
_KNOT_DASH = (0, (2, 3))

# (Samples attribute, axis label, Link limit, Peaks attribute) per panel.
_PANELS = [
    ("angle", "angle (rad)", None, None),
    ("velocity", "velocity (rad/s)", "max_velocity", "velocity"),
    ("acceleration", "acceleration (rad/s²)", "max_acceleration", "acceleration"),
    ("jerk", "jerk (rad/s³)", "max_jerk", "jerk"),
    ("torque", "torque (N·m)", "max_torque", "torque"),
]


def _pyplot():
    import matplotlib.pyplot as plt  # on first use: importing it is slow, and picks a backend

    return plt


def _color(joint):
    return JOINT_COLORS[joint % len(JOINT_COLORS)]


def _limits(links, limit):
    """(value, joint) of each dashed line of a panel: +-limit, or the joint range for the angle."""
    out = []
    for k, link in enumerate(links):
        if limit is None:
            out += [(link.joint_min, k), (link.joint_max, k)]
        else:
            out += [(getattr(link, limit), k), (-getattr(link, limit), k)]
    return out


def _peak_note(result, links, peak):
    if peak is None:
        return "limits: the joint ranges"
    peaks = getattr(result.duration.peak, peak)
    shares = [p / getattr(link, "max_" + peak) for p, link in zip(peaks, links)]
    joint = int(np.argmax(shares))
    share = shares[joint]
    verdict = ": OVER" if share > 1.0 else ", within it" if share > 0.9995 else ""
    return f"peak {100 * share:.1f}% of its limit (joint {joint + 1}){verdict}"


def joints(result, fig=None):
    """The five panels of joints.svg for a result with a trajectory; returns the Figure."""
    if result.trajectory is None:
        raise ValueError(f"joints: the result has no trajectory (status {result.status})")
    trajectory = result.trajectory
    links = trajectory.robot.links
    T = trajectory.duration
    s = trajectory.sample(np.linspace(0.0, T, _SAMPLES))
    if fig is None:
        fig = _pyplot().figure(figsize=(8, 10), layout="constrained")
    axes = fig.subplots(len(_PANELS), 1, sharex=True)
    for ax, (quantity, label, limit, peak) in zip(axes, _PANELS):
        values = getattr(s, quantity)
        lines = _limits(links, limit)
        n = len(links)
        for value, k in lines:
            # Each joint's dashes are shifted by one dash, so coinciding limits show every colour.
            dashes = (4 * k, (4, 4 * (n - 1))) if n > 1 else (0, (4, 3))
            ax.axhline(value, color=_color(k), linewidth=1.0, linestyle=dashes)
        for k in range(n):
            ax.plot(s.time, values[:, k], color=_color(k), linewidth=1.5, label=f"joint {k + 1}")
        lo = min(values.min(), min(v for v, _ in lines))
        hi = max(values.max(), max(v for v, _ in lines))
        span = hi - lo if hi > lo else 1.0
        ax.set_ylim(lo - 0.06 * span, hi + 0.06 * span)
        ax.set_xlim(0.0, T)
        ax.set_ylabel(label)
        ax.set_title(_peak_note(result, links, peak), loc="right", fontsize="small", color=_MUTED)
        ax.grid(True, color="#e6e6e6", linewidth=0.6)
        for r in trajectory.path.knots:  # a piecewise path: where its pieces meet, t = r T
            ax.axvline(r * T, color=_MUTED, linewidth=0.8, linestyle=_KNOT_DASH, gid="knot")
    axes[-1].set_xlabel("time (s)")
    handles, names = axes[0].get_legend_handles_labels()
    handles.append(Line2D([], [], color=_MUTED, linestyle="--"))
    names.append("limit (±)")
    if trajectory.path.piecewise:
        handles.append(Line2D([], [], color=_MUTED, linewidth=0.8, linestyle=_KNOT_DASH))
        names.append("knot")
    axes[0].legend(handles, names, loc="lower left", bbox_to_anchor=(0, 1.12), ncol=len(names), frameon=False,
                   fontsize="small")
    fig.suptitle(f"Joints: {result.problem}, T = {T:.3f} s", x=0.02, ha="left", fontweight="bold")
    return fig


def _poses(problem, result, r):
    """Joint positions (len(r), dof + 1, 2) along the path, or at start (r < 0.5) / goal without one."""
    path = result.path.path
    if path is not None and path.dof == problem.robot.dof:
        return joint_positions(problem.robot, path.evaluate(np.asarray(r)))
    return joint_positions(problem.robot, np.where(np.asarray(r)[:, None] < 0.5, problem.start, problem.goal))


def _outcome(result, has_path):
    if result.trajectory is not None:
        return ""
    if result.status == "no_collision_free_path":
        return ": no collision-free path found"
    return ": a path, but no feasible duration" if has_path else f": {result.status}"


def _draw_obstacles(ax, world):
    for polygon in world.polygons:
        ax.add_patch(patches.Polygon(polygon.vertices, closed=True, facecolor=_OBSTACLE_FILL,
                                     edgecolor=_OBSTACLE_EDGE, linewidth=1.0, zorder=1))
    for circle in world.circles:
        ax.add_patch(patches.Circle(circle.center, circle.radius, facecolor=_OBSTACLE_FILL,
                                    edgecolor=_OBSTACLE_EDGE, linewidth=1.0, zorder=1))


def _points_per_metre(ax):
    x0, x1 = ax.get_xlim()
    width_inches = ax.get_position().width * ax.figure.get_figwidth()
    return 72.0 * width_inches / (x1 - x0)


def motion(problem, result, ax=None):
    """motion.svg for a problem and its result: the arm at ten instants; returns the Figure."""
    has_path = result.path.path is not None and result.path.path.dof == problem.robot.dof
    trace = _poses(problem, result, np.linspace(0.0, 1.0, _SAMPLES))
    instants = _poses(problem, result, np.linspace(0.0, 1.0, _INSTANTS if has_path else 2))
    if ax is None:
        fig, ax = _pyplot().subplots(figsize=(8, 7), layout="constrained")
    _draw_obstacles(ax, problem.world)

    # The view holds every pose, every obstacle and the base, padded by 6%, at equal aspect.
    boxes = [trace.reshape(-1, 2), problem.robot.base[None, :]]
    boxes += [p.vertices for p in problem.world.polygons]
    boxes += [np.array([c.center - c.radius, c.center + c.radius]) for c in problem.world.circles]
    points = np.concatenate(boxes)
    lo, hi = points.min(axis=0), points.max(axis=0)
    pad = 0.06 * (hi - lo).max()
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal")

    radii = np.array([link.radius for link in problem.robot.links])
    scale = _points_per_metre(ax)
    for i, pose in enumerate(instants):
        u = i / (len(instants) - 1)
        end = i in (0, len(instants) - 1)
        color = _LIGHT + u * (_DARK - _LIGHT)
        width = np.maximum(3.0 if end else 2.0, 2.0 * radii * scale)
        for k in range(len(pose) - 1):
            ax.plot(pose[k:k + 2, 0], pose[k:k + 2, 1], color=color, linewidth=width[k], solid_capstyle="round",
                    zorder=2)
        ax.plot(pose[1:-1, 0], pose[1:-1, 1], "o", markersize=4, markerfacecolor="white", markeredgecolor=color,
                zorder=3)
    knots = result.path.path.knots if has_path else []
    for pose in _poses(problem, result, np.asarray(knots)) if len(knots) else []:
        for k in range(len(pose) - 1):
            ax.plot(pose[k:k + 2, 0], pose[k:k + 2, 1], color=_KNOT_ARM, linewidth=2.0, solid_capstyle="round",
                    zorder=2, gid="arm-knot")
    ax.plot(*problem.robot.base, marker="^", markersize=11, color=_INK, zorder=4)

    if has_path:
        ax.plot(trace[:, -1, 0], trace[:, -1, 1], color=_TRACE, linewidth=1.8, zorder=4)
    for label, theta in (("A", problem.start), ("B", problem.goal)):
        tip = joint_positions(problem.robot, theta)[-1]
        ax.plot(*tip, "o", markersize=8, markerfacecolor="white", markeredgecolor=_INK, markeredgewidth=1.5, zorder=5)
        ax.annotate(label, tip, xytext=(6, 6), textcoords="offset points", fontweight="bold", color=_INK, zorder=5)

    _motion_legend(ax, problem, result, has_path)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"Motion: {problem.name}{_outcome(result, has_path)}", loc="left", fontweight="bold")
    return ax.figure


def _motion_legend(ax, problem, result, has_path):
    handles, names = [], []
    if has_path:
        T = result.trajectory.duration if result.trajectory is not None else None
        names.append(f"arm every {T / (_INSTANTS - 1):.2f} s, light to dark" if T else f"arm at {_INSTANTS} instants")
        handles.append(Line2D([], [], color=_DARK, linewidth=3))
        names.append("end-effector path")
        handles.append(Line2D([], [], color=_TRACE, linewidth=2))
        if result.path.path.piecewise:
            names.append("arm at a knot (pieces meet)")
            handles.append(Line2D([], [], color=_KNOT_ARM, linewidth=2))
    else:
        names.append("start and goal poses")
        handles.append(Line2D([], [], color=_DARK, linewidth=3))
    if not problem.world.empty():
        names.append("obstacle")
        handles.append(patches.Patch(facecolor=_OBSTACLE_FILL, edgecolor=_OBSTACLE_EDGE))
    ax.legend(handles, names, loc="best", fontsize="small")
