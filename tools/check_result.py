#!/usr/bin/env python3
"""Independent checker for heptaplan results, written from the contract (docs/usage.md and the
scene/result contract) only, not from heptaplan's sources.

    python3 tools/check_result.py SCENE.yaml OUTDIR_OR_RESULT.json

Prints one line per check (PASS/FAIL/INFO/SKIP) and exits 0 if every check holds, 1 if any
fails, 2 if the scene or result cannot be read.  Standard library plus PyYAML, no numpy.

The dynamics are deliberately derived differently from a Newton-Euler recursion: M(q) is built
from the centre-of-mass Jacobians, C(q, q') from the Christoffel symbols of M with dM/dq taken
by central finite differences, G(q) as the gradient of the potential -sum m g.c.
"""
import csv
import json
import math
import os
import sys

import yaml

TWO_PI = 2.0 * math.pi
FD_STEP = 1e-5          # central differences of M: truncation ~h^2, rounding ~eps/h, both ~1e-10
TORQUE_REL_TOL = 1e-6   # well above the finite-difference error measured (printed) below
FAILED = []


class InputError(Exception):
    pass


def report(ok, name, detail):
    print(("PASS " if ok else "FAIL ") + name + ": " + detail)
    if not ok:
        FAILED.append(name)


def rel_diff(a, b, floor=1e-300):
    return abs(a - b) / max(abs(a), abs(b), floor)


# ---------------------------------------------------------------- scene reading (contract)

def num(x, what):
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise InputError(f"{what}: expected a finite number, got {x!r}")
    return float(x)


def vec2(x, what):
    if not isinstance(x, list) or len(x) != 2:
        raise InputError(f"{what}: expected [x, y]")
    return (num(x[0], what), num(x[1], what))


def solve_pose(pose, links, what):
    """3-link inverse kinematics as the contract defines it (elbow side, then 2-pi shifting)."""
    if len(links) != 3:
        raise InputError(f"{what}: a pose needs exactly 3 links")
    px, py = vec2(pose["position"], what + ".position")
    phi3 = num(pose["orientation"], what + ".orientation")
    elbow = pose.get("elbow")
    if elbow not in ("up", "down"):
        raise InputError(f"{what}.elbow: must be up or down")
    l1, l2, l3 = (lk["length"] for lk in links)
    bx, by = links[0]["base"]
    wx, wy = px - l3 * math.cos(phi3) - bx, py - l3 * math.sin(phi3) - by  # wrist, from base
    c2 = (wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2 * l1 * l2)
    if abs(c2) > 1 + 1e-12:
        raise InputError(f"{what}: pose out of reach")
    t2 = math.acos(max(-1.0, min(1.0, c2)))
    if elbow == "up":       # up: sin(theta_2) < 0, elbow on the left of base->wrist
        t2 = -t2
    t1 = math.atan2(wy, wx) - math.atan2(l2 * math.sin(t2), l1 + l2 * math.cos(t2))
    t3 = phi3 - t1 - t2
    out = []
    for k, a in enumerate((t1, t2, t3)):
        lo, hi = links[k]["limits"]
        mid = 0.5 * (lo + hi)
        fits = [a + TWO_PI * n for n in range(math.ceil((lo - a) / TWO_PI) - 1,
                                              math.floor((hi - a) / TWO_PI) + 2)
                if lo <= a + TWO_PI * n <= hi]
        if not fits:
            raise InputError(f"{what}: pose reachable only outside the joint limits")
        out.append(min(fits, key=lambda v: (abs(v - mid), v)))   # nearest middle, lower on tie
    return out


def read_scene(path):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise InputError(f"cannot read scene {path}: {e}")
    if not isinstance(doc, dict) or "robot" not in doc:
        raise InputError("scene: missing robot")
    robot = doc["robot"]
    base = vec2(robot.get("base", [0.0, 0.0]), "robot.base")
    gravity = vec2(robot.get("gravity", [0.0, 0.0]), "robot.gravity")
    links = []
    for i, lk in enumerate(robot.get("links") or []):
        w = f"robot.links[{i}]"
        L, m = num(lk["length"], w + ".length"), num(lk["mass"], w + ".mass")
        links.append({
            "length": L, "mass": m, "base": base,
            "vmax": num(lk["max_velocity"], w), "amax": num(lk["max_acceleration"], w),
            "jmax": num(lk["max_jerk"], w), "tmax": num(lk["max_torque"], w),
            "com": num(lk.get("com", 0.5), w + ".com"),
            "inertia": num(lk.get("inertia", m * L * L / 12.0), w + ".inertia"),
            "limits": tuple(num(v, w + ".joint_limits") for v in lk.get("joint_limits", [0.0, TWO_PI])),
            "radius": num(lk.get("radius", 0.0), w + ".radius"),
        })
    if not links:
        raise InputError("robot.links: at least one link required")
    obstacles = []
    for i, ob in enumerate(doc.get("obstacles") or []):
        if "polygon" in ob:
            obstacles.append(("polygon", [vec2(p, f"obstacles[{i}]") for p in ob["polygon"]]))
        elif "circle" in ob:
            c = ob["circle"]
            obstacles.append(("circle", (vec2(c["center"], f"obstacles[{i}]"), num(c["radius"], "radius"))))
        else:
            raise InputError(f"obstacles[{i}]: neither polygon nor circle")
    ends = {}
    for key in ("start", "goal"):
        e = doc[key]
        if "joints" in e:
            ends[key] = [num(v, key + ".joints") for v in e["joints"]]
        else:
            ends[key] = solve_pose(e, links, key)
        if len(ends[key]) != len(links):
            raise InputError(f"{key}: {len(ends[key])} joints for {len(links)} links")
    planner = doc.get("planner") or {}
    name = doc.get("name") or os.path.splitext(os.path.basename(path))[0]
    return {"name": name, "links": links, "base": base, "gravity": gravity,
            "obstacles": obstacles, "start": ends["start"], "goal": ends["goal"],
            "torque_weight": float(planner.get("torque_weight", 0.9)),
            "min_clearance": float(planner.get("min_clearance", 0.0)),
            "samples": int(planner.get("samples", 101)),
            "duration_range": planner.get("duration_range", [0.0, 100.0]),
            "coefficient_range": planner.get("coefficient_range", [-100.0, 100.0])}


# ---------------------------------------------------------------- polynomials and search

def poly(c, r, d=0):
    """d-th r-derivative of sum c_i r^i (Horner on the differentiated coefficients)."""
    cd = list(c)
    for _ in range(d):
        cd = [i * cd[i] for i in range(1, len(cd))]
    v = 0.0
    for a in reversed(cd):
        v = v * r + a
    return v


class Path:
    """The joint path: pieces tiling [0, 1], each with one row per joint in its own parameter
    u = (r - begin) / (end - begin); a one-piece path is the contract's `coefficients` (u = r).
    d-th r-derivative = d-th u-derivative / (end - begin)^d."""

    def __init__(self, pieces):
        self.pieces = pieces            # [(begin, end, rows)]
        self.n = len(pieces[0][2])

    def piece_at(self, r):
        """The piece holding r: a knot belongs to the piece that begins there (r = 1 to the last)."""
        for p in self.pieces[:-1]:
            if r < p[1]:
                return p
        return self.pieces[-1]

    def value(self, k, r, d=0):
        b, e, rows = self.piece_at(r)
        length = e - b
        return poly(rows[k], (r - b) / length, d) / length ** d

    def knots(self):
        return [p[0] for p in self.pieces[1:]]


def read_path(res, n):
    """The path of result.json: exactly one of path.coefficients and path.pieces. A malformed
    shape or tiling is unreadable input (InputError)."""
    path = res["path"]
    has_rows, has_pieces = path.get("coefficients") is not None, path.get("pieces") is not None
    if has_rows == has_pieces:
        raise InputError("path: needs exactly one of 'coefficients' and 'pieces', got "
                         + ("both" if has_rows else "neither"))

    def rows(x, what):
        if not isinstance(x, list) or len(x) != n:
            raise InputError(f"{what}: expected {n} rows (one per link)")
        for k, row in enumerate(x):
            if not isinstance(row, list) or len(row) != 8:
                raise InputError(f"{what}[{k}]: expected 8 coefficients")
        return [[num(v, f"{what}[{k}]") for v in row] for k, row in enumerate(x)]

    if has_rows:
        return Path([(0.0, 1.0, rows(path["coefficients"], "path.coefficients"))])
    if not isinstance(path["pieces"], list) or not path["pieces"]:
        raise InputError("path.pieces: expected a non-empty list")
    pieces, end = [], 0.0
    for i, piece in enumerate(path["pieces"]):
        what = f"path.pieces[{i}]"
        if not isinstance(piece, dict) or not isinstance(piece.get("r"), list) or len(piece["r"]) != 2:
            raise InputError(f"{what}: expected {{'r': [begin, end], 'coefficients': [...]}}")
        b, e = num(piece["r"][0], what + ".r"), num(piece["r"][1], what + ".r")
        if abs(b - end) > 1e-12 or not e > b:
            raise InputError(f"{what}.r: [{b!r}, {e!r}] does not continue the tiling at r = {end!r} "
                             "(gap, overlap, wrong order or zero length)")
        pieces.append((b, e, rows(piece.get("coefficients"), what + ".coefficients")))
        end = e
    if abs(end - 1.0) > 1e-12:
        raise InputError(f"path.pieces: the last piece ends at r = {end!r}, not 1")
    return Path(pieces)


def check_knots(path):
    """theta and its first three r-derivatives agree at every knot (1e-9 relative to max(1, the
    larger magnitude)), from each side's own polynomial at u = 1 and u = 0."""
    worst, where = 0.0, None
    for (b0, e0, left), (b1, e1, right) in zip(path.pieces, path.pieces[1:]):
        for k in range(path.n):
            for d in range(4):
                a, b = poly(left[k], 1.0, d) / (e0 - b0) ** d, poly(right[k], 0.0, d) / (e1 - b1) ** d
                err = abs(a - b) / max(1.0, abs(a), abs(b))
                if err > worst:
                    worst, where = err, f"r = {b1!r}, joint {k + 1}, derivative {d}: {a!r} vs {b!r}"
    report(worst <= 1e-9, "knot continuity",
           f"{len(path.pieces) - 1} knots at r = {path.knots()}; theta and d1..d3 in r agree, worst relative "
           f"jump {worst:.1e} (tol 1e-9)" + (f" at {where}" if where else ""))


def golden_max(f, a, b, iters=60):
    """Maximise f on [a, b] (assumed unimodal there: a grid cell pair around a local max)."""
    g = (math.sqrt(5) - 1) / 2
    x1, x2 = b - g * (b - a), a + g * (b - a)
    f1, f2 = f(x1), f(x2)
    for _ in range(iters):
        if f1 < f2:
            a, x1, f1 = x1, x2, f2
            x2 = a + g * (b - a)
            f2 = f(x2)
        else:
            b, x2, f2 = x2, x1, f1
            x1 = b - g * (b - a)
            f1 = f(x1)
    return max((f1, x1), (f2, x2), (f(a), a), (f(b), b))


def grid_max(f, n, vals=None):
    """Max of f over [0, 1]: n grid points, then golden refinement of each grid local maximum
    that comes close to the largest one (refining the others cannot change the answer)."""
    rs = [i / (n - 1) for i in range(n)]
    vals = vals if vals is not None else [f(r) for r in rs]
    best = max(zip(vals, rs))
    spread = max(vals) - min(vals)
    for i, v in enumerate(vals):
        left, right = vals[max(i - 1, 0)], vals[min(i + 1, n - 1)]
        flat = v == left == right   # inside a plateau (e.g. clearance clipped at 0): skip
        if v >= left and v >= right and not flat and v >= best[0] - 0.1 * spread:
            best = max(best, golden_max(f, rs[max(i - 1, 0)], rs[min(i + 1, n - 1)]))
    return best   # (value, r)


# ---------------------------------------------------------------- kinematics and dynamics

def joints_xy(scene, q):
    """p_0 .. p_N by forward kinematics, and the absolute angles phi_1 .. phi_N."""
    pts, phis = [scene["base"]], []
    phi = 0.0
    for lk, qk in zip(scene["links"], q):
        phi += qk
        x, y = pts[-1]
        pts.append((x + lk["length"] * math.cos(phi), y + lk["length"] * math.sin(phi)))
        phis.append(phi)
    return pts, phis


def com_jacobians(scene, q):
    """J[k][j] = d c_k / d q_j (2-vector): link i's direction rotates with every q_j, j <= i."""
    _, phis = joints_xy(scene, q)
    n = len(q)
    J = []
    for k in range(n):
        col = []
        for j in range(n):
            dx = dy = 0.0
            if j <= k:
                for i in range(j, k + 1):
                    s = scene["links"][i]["length"] * (scene["links"][k]["com"] if i == k else 1.0)
                    dx -= s * math.sin(phis[i])
                    dy += s * math.cos(phis[i])
            col.append((dx, dy))
        J.append(col)
    return J


def mass_matrix(scene, q):
    """M = sum_k m_k J_vk^T J_vk + I_k J_wk^T J_wk, with J_wk = [1 .. 1 (k times), 0 ..]."""
    n = len(q)
    J = com_jacobians(scene, q)
    M = [[0.0] * n for _ in range(n)]
    for k, lk in enumerate(scene["links"]):
        for i in range(k + 1):
            for j in range(k + 1):
                M[i][j] += lk["mass"] * (J[k][i][0] * J[k][j][0] + J[k][i][1] * J[k][j][1]) + lk["inertia"]
    return M


def torque(scene, q, qd, qdd, h=FD_STEP):
    n = len(q)
    M = mass_matrix(scene, q)
    dM = []   # dM[k][i][j] = dM_ij / dq_k, central differences
    for k in range(n):
        qp, qm = list(q), list(q)
        qp[k] += h
        qm[k] -= h
        Mp, Mm = mass_matrix(scene, qp), mass_matrix(scene, qm)
        dM.append([[(Mp[i][j] - Mm[i][j]) / (2 * h) for j in range(n)] for i in range(n)])
    J = com_jacobians(scene, q)
    gx, gy = scene["gravity"]
    tau = []
    for i in range(n):
        t = sum(M[i][j] * qdd[j] for j in range(n))
        # Christoffel symbols of the first kind: c_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2
        t += sum(0.5 * (dM[k][i][j] + dM[j][i][k] - dM[i][j][k]) * qd[j] * qd[k]
                 for j in range(n) for k in range(n))
        # G_i = dV/dq_i, V = -sum_k m_k g . c_k
        t -= sum(lk["mass"] * (gx * J[k][i][0] + gy * J[k][i][1]) for k, lk in enumerate(scene["links"]))
        tau.append(t)
    return tau


def state(path, T, r):
    q = [path.value(k, r) for k in range(path.n)]
    qd = [path.value(k, r, 1) / T for k in range(path.n)]
    qdd = [path.value(k, r, 2) / T ** 2 for k in range(path.n)]
    return q, qd, qdd


# ---------------------------------------------------------------- geometry

def point_seg_dist(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def seg_seg_dist(a, b, c, d):
    d1, d2, d3, d4 = cross(c, d, a), cross(c, d, b), cross(a, b, c), cross(a, b, d)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0   # proper crossing
    # otherwise (apart, touching or collinear) the minimum is at an endpoint of one of the two
    return min(point_seg_dist(a, c, d), point_seg_dist(b, c, d),
               point_seg_dist(c, a, b), point_seg_dist(d, a, b))


def inside_polygon(p, poly_pts):
    """Even-odd ray casting; either winding works. Boundary points get distance 0 anyway."""
    x, y = p
    inside = False
    for i in range(len(poly_pts)):
        (x1, y1), (x2, y2) = poly_pts[i], poly_pts[i - 1]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def clearance(scene, q):
    """Smallest (distance - link radius) over links and obstacles, clipped at 0."""
    pts, _ = joints_xy(scene, q)
    m = math.inf
    for k, lk in enumerate(scene["links"]):
        a, b = pts[k], pts[k + 1]
        for kind, shape in scene["obstacles"]:
            if kind == "circle":
                d = point_seg_dist(shape[0], a, b) - shape[1]
            elif inside_polygon(a, shape):
                d = 0.0   # a link wholly inside has its endpoint inside; a crossing one hits an edge
            else:
                d = min(seg_seg_dist(a, b, shape[i - 1], shape[i]) for i in range(len(shape)))
            m = min(m, max(0.0, d - lk["radius"]))
    return m


# ---------------------------------------------------------------- the checks

def check_success(scene, res, outdir):
    links, n = scene["links"], len(scene["links"])
    path = read_path(res, n)   # its shape and tiling (else unreadable input)
    T = float(res["trajectory"]["duration"])
    one = len(path.pieces) == 1
    if one:
        report(True, "coefficients shape", f"{n} rows of {[8] * n} for {n} links")
    else:
        report(True, "pieces shape", f"{len(path.pieces)} pieces of {n} rows of 8 for {n} links, tiling [0, 1] "
               f"with ends at r = {[p[0] for p in path.pieces] + [1.0]} (tol 1e-12)")
    report(res.get("scene") == scene["name"], "scene name", f"{res.get('scene')!r} vs {scene['name']!r}")
    lo, hi = (float(v) for v in scene["duration_range"])
    report(T > 0 and lo <= T <= hi, "duration in range", f"T = {T!r}, duration_range [{lo}, {hi}]")
    if one:
        coeffs = path.pieces[0][2]
        clo, chi = (float(v) for v in scene["coefficient_range"])
        report(all(clo <= c[6] <= chi and clo <= c[7] <= chi for c in coeffs), "a6, a7 in coefficient_range",
               f"[{clo}, {chi}]")
    else:
        print(f"INFO {len(path.pieces)} pieces; coefficient_range bounds the one-piece path's a6, a7 only")
        check_knots(path)

    # Boundary conditions, tolerance 1e-9 relative to the size of the terms summed (abs below 1).
    worst = 0.0
    first, last = path.pieces[0], path.pieces[-1]
    for k in range(n):
        c0, c1 = first[2][k], last[2][k]
        l0, l1 = first[1] - first[0], last[1] - last[0]
        for val, want, terms in ((c0[0], scene["start"][k], [c0[0]]), (sum(c1), scene["goal"][k], c1),
                                 (c0[1] / l0, 0.0, [c0[1] / l0]), (2 * c0[2] / l0 ** 2, 0.0, [c0[2] / l0 ** 2]),
                                 (poly(c1, 1.0, 1) / l1, 0.0, [i * c1[i] / l1 for i in range(8)]),
                                 (poly(c1, 1.0, 2) / l1 ** 2, 0.0, [i * (i - 1) * c1[i] / l1 ** 2 for i in range(8)])):
            worst = max(worst, abs(val - want) / max(1.0, sum(abs(t) for t in terms)))
    # The one-piece path has a1 = a2 = 0 exactly (the contract's form); pieces only to 1e-9.
    exact = not one or all(c[1] == 0 and c[2] == 0 for c in path.pieces[0][2])
    report(worst <= 1e-9 and exact, "boundary conditions",
           f"theta(0)=start, theta(1)=goal, zero r-velocity/acceleration at both ends"
           f"{', a1=a2=0' if one else ''}; worst scaled residual {worst:.2e} (tol 1e-9)")

    # Joint limits: 20001 points plus golden refinement of the extremes.
    for k in range(n):
        jl, jh = links[k]["limits"]
        top = grid_max(lambda r: path.value(k, r), 20001)[0]
        bot = -grid_max(lambda r: -path.value(k, r), 20001)[0]
        report(jl - 1e-12 <= bot and top <= jh + 1e-12, f"joint {k + 1} limits",
               f"theta in [{bot:.12g}, {top:.12g}], limits [{jl:.12g}, {jh:.12g}]")

    # Velocity, acceleration, jerk: exact polynomials in r, so dense grid + refinement is exact
    # to rounding; claimed peaks must agree within 1e-6 relative.
    peaks = res["trajectory"]["peak"]
    for d, key, lim in ((1, "velocity", "vmax"), (2, "acceleration", "amax"), (3, "jerk", "jmax")):
        for k in range(n):
            mine = grid_max(lambda r: abs(path.value(k, r, d)), 20001)[0] / T ** d
            limit = links[k][lim]
            claimed = float(peaks[key][k])
            report(mine <= limit * (1 + 1e-9), f"{key} joint {k + 1} limit",
                   f"peak {mine:.10g} <= {limit:g} (margin 1e-9 rel)")
            report(rel_diff(claimed, mine) <= 1e-6, f"{key} joint {k + 1} claimed peak",
                   f"claimed {claimed:.10g} vs measured {mine:.10g}, rel diff {rel_diff(claimed, mine):.1e} (tol 1e-6)")

    # Torque: own Lagrangian dynamics on 2001 points of r, refined near the maxima.
    tau_at = lambda r: torque(scene, *state(path, T, r))
    grid = [tau_at(i / 2000) for i in range(2001)]
    for k in range(n):
        mine, rk = grid_max(lambda r: abs(tau_at(r)[k]), 2001, [abs(t[k]) for t in grid])
        # Estimate the finite-difference error honestly: same point with step 2h.
        fd_err = abs(abs(torque(scene, *state(path, T, rk), h=2 * FD_STEP)[k]) - mine)
        limit, claimed = links[k]["tmax"], float(peaks["torque"][k])
        report(mine <= limit * (1 + 1e-7), f"torque joint {k + 1} limit",
               f"peak {mine:.10g} at r={rk:.6f} <= {limit:g} (margin 1e-7 rel)")
        rd = abs(claimed - mine) / max(mine, 1e-6 * limit)
        report(rd <= TORQUE_REL_TOL, f"torque joint {k + 1} claimed peak",
               f"claimed {claimed:.10g} vs measured {mine:.10g}, rel diff {rd:.1e} "
               f"(tol {TORQUE_REL_TOL:g}; own finite-difference error ~{fd_err:.1e} N m)")

    # Collision: clearance at 20001 samples, golden refinement of the smallest one.
    if not scene["obstacles"]:
        report(res.get("clearance") is None, "clearance", f"no obstacles, claimed {res.get('clearance')!r} (want null)")
    else:
        N = 20001
        f = lambda r: -clearance(scene, [path.value(k, r) for k in range(n)])
        best, rb = grid_max(f, N)   # refines every grid local minimum close to the smallest
        best = -best
        report(best > 0, "collision free", f"smallest sampled clearance {best:.9g} m at r~{rb:.6f} (20001 samples + refinement)")
        claimed = res.get("clearance")
        margin = scene["min_clearance"]
        if margin > 0:
            report(best >= margin and claimed is not None and float(claimed) >= margin, "min_clearance kept",
                   f"sampled minimum {best:.9g} m and claimed {claimed!r} must be >= planner.min_clearance {margin:g} m")
        # A lower bound within the tolerance the result states, which may not exceed 1 mm or 1% of
        # the clearance (heptaplan's: 1e-4 m or 0.5%; 1e-6 m in the paper's mode).
        tolerance = float(res.get("certificate", {}).get("tolerance", 1e-3))
        loosest = max(1e-3, 0.01 * best)
        ok = claimed is not None and tolerance <= loosest and best - tolerance - 1e-6 <= float(claimed) <= best + 1e-6
        report(ok, "claimed clearance", f"claimed {claimed!r} vs sampled minimum {best:.9g}, "
               f"claimed - measured = {float(claimed or 0) - best:.2e} m (must be <= +1e-6 and >= -{tolerance:.3g} "
               f"- 1e-6, the stated certificate.tolerance, itself <= {loosest:.3g}: sampling only overestimates "
               f"the true minimum)")

    # Path fitness: composite Simpson on 20000 intervals in all, per piece (the integrand is
    # smooth within each; error << 1e-4).
    fk = []
    for k in range(n):
        f = 0.0
        for b, e, rows in path.pieces:
            m = max(2, 2 * round(10000 * (e - b)))
            g = lambda u: math.sqrt(1 + (poly(rows[k], u, 1) / (e - b)) ** 2)
            f += (e - b) * sum((1 if i in (0, m) else 4 if i % 2 else 2) * g(i / m) for i in range(m + 1)) / (3 * m)
        fk.append(f)
    claimed_f = float(res["path"]["fitness"])
    report(rel_diff(claimed_f, 1 / sum(fk)) <= 1e-4, "path fitness",
           f"claimed {claimed_f:.10g} vs {1 / sum(fk):.10g}, rel diff {rel_diff(claimed_f, 1 / sum(fk)):.1e} (tol 1e-4)")
    jd = [float(v) for v in res["path"]["joint_distance"]]
    worst = max(rel_diff(a, b) for a, b in zip(jd, fk)) if len(jd) == n else math.inf
    report(worst <= 1e-4, "joint distances", f"claimed {jd} vs {[round(v, 8) for v in fk]}, worst rel diff {worst:.1e} (tol 1e-4)")
    hist = res["path"].get("history") or []
    esc = next((i + 1 for i, v in enumerate(hist) if v > 0), None)
    report(res["path"].get("escape_generation") == esc, "escape generation",
           f"claimed {res['path'].get('escape_generation')!r}, first non-zero in history: {esc!r}")

    # Trajectory fitness F2 = 1 / (a T + (1 - a) S), S the mean torque norm over `samples` points.
    s, a = scene["samples"], scene["torque_weight"]
    S = sum(math.sqrt(sum(t * t for t in tau_at(i / (s - 1)))) for i in range(s)) / s
    F2, claimed_f2 = 1 / (a * T + (1 - a) * S), float(res["trajectory"]["fitness"])
    report(rel_diff(claimed_f2, F2) <= 1e-4, "trajectory fitness",
           f"claimed {claimed_f2:.10g} vs {F2:.10g} (a={a}, samples={s}, S={S:.8g}), rel diff {rel_diff(claimed_f2, F2):.1e} (tol 1e-4)")

    check_csv(scene, path, T, os.path.join(outdir, "trajectory.csv"))


def check_csv(scene, path, T, csv_file):
    n = path.n
    if not os.path.exists(csv_file):
        print("SKIP trajectory.csv: not present beside result.json")
        return
    with open(csv_file, newline="") as f:
        rows = list(csv.reader(f))
    want = (["t"] + [f"{q}_{k}" for q in ("theta", "velocity", "acceleration", "jerk", "torque")
                     for k in range(1, n + 1)] + ["x_ee", "y_ee"])
    report(rows[0] == want, "csv header", ",".join(rows[0]) if rows[0] != want else f"{len(want)} columns as in the contract")
    data = [[float(v) for v in row] for row in rows[1:] if row]
    m = len(data)
    spacing = max(abs(row[0] - i * T / (m - 1)) for i, row in enumerate(data)) if m > 1 else math.inf
    report(m >= 2 and data[0][0] == 0 and abs(data[-1][0] - T) <= 1e-12 * T and spacing <= 1e-12 * max(T, 1),
           "csv time grid", f"{m} rows, t from {data[0][0] if data else None!r} to {data[-1][0] if data else None!r} "
           f"(T={T!r}), max deviation from even spacing {spacing:.1e}")
    kin_err = tau_err = ee_err = 0.0
    for row in data:
        r = row[0] / T
        mine = [path.value(k, r, d) / T ** d for d in range(4) for k in range(n)]
        for v, w in zip(row[1:1 + 4 * n], mine):
            kin_err = max(kin_err, abs(v - w) / max(1.0, abs(w)))
        tau = torque(scene, *state(path, T, r))
        for k, (v, w) in enumerate(zip(row[1 + 4 * n:1 + 5 * n], tau)):
            tau_err = max(tau_err, abs(v - w) / max(abs(w), 1e-3 * scene["links"][k]["tmax"]))
        ee = joints_xy(scene, mine[:n])[0][-1]
        ee_err = max(ee_err, math.hypot(row[-2] - ee[0], row[-1] - ee[1]))
    report(kin_err <= 1e-9, "csv angles/velocities/accelerations/jerks", f"worst diff {kin_err:.1e} (tol 1e-9, relative above 1)")
    report(tau_err <= TORQUE_REL_TOL, "csv torques", f"worst rel diff {tau_err:.1e} (tol {TORQUE_REL_TOL:g}, floor 1e-3 of the limit)")
    report(ee_err <= 1e-9, "csv end effector", f"worst distance {ee_err:.1e} m (tol 1e-9)")


def main(argv):
    if len(argv) != 3:
        print("usage: check_result.py SCENE.yaml OUTDIR_OR_RESULT.json", file=sys.stderr)
        return 2
    try:
        scene = read_scene(argv[1])
        rpath = os.path.join(argv[2], "result.json") if os.path.isdir(argv[2]) else argv[2]
        with open(rpath) as f:
            res = json.load(f)
        for key in ("scene", "status", "seed", "path", "trajectory", "clearance"):
            res[key]
        for key in ("fitness", "joint_distance", "escape_generation", "history"):
            res["path"][key]
        if res["status"] == "success":
            read_path(res, len(scene["links"]))   # exactly one of coefficients / pieces, well tiled
        elif "coefficients" not in res["path"] and "pieces" not in res["path"]:
            raise KeyError("coefficients")
        for key in ("duration", "fitness", "peak"):
            res["trajectory"][key]
    except (InputError, OSError, ValueError, KeyError, TypeError) as e:
        print(f"ERROR unreadable input: {type(e).__name__}: {e}")
        return 2
    print(f"INFO scene {scene['name']}: {len(scene['links'])} links, {len(scene['obstacles'])} obstacles, "
          f"start {scene['start']}, goal {scene['goal']}; status {res['status']!r}")
    if res["status"] != "success":
        ok = res["status"] in ("no_collision_free_path", "no_feasible_duration")
        report(ok, "failure result", f"status {res['status']!r}, all contract keys present; nothing to verify")
        return 0 if ok else 1
    try:
        check_success(scene, res, os.path.dirname(os.path.abspath(rpath)))
    except (ValueError, KeyError, TypeError, IndexError, ZeroDivisionError) as e:
        print(f"ERROR malformed result: {type(e).__name__}: {e}")
        return 2
    print(f"{'FAILED: ' + ', '.join(FAILED) if FAILED else 'ALL CHECKS PASSED'}")
    return 1 if FAILED else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
