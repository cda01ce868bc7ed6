"""Example: plan paper case 1 from Python, read the motion as NumPy arrays, and draw it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/01_plan_paper_case_1.py [OUTDIR]

Shows both figures in a window when there is a display; saves them as PNGs into OUTDIR
(default out/python_paper_case_1) either way.
"""

import os
import sys

import matplotlib

if not os.environ.get("DISPLAY") and not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")  # no display: draw into files only

import matplotlib.pyplot as plt
import numpy as np

import heptaplan
import heptaplan.plot

here = os.path.dirname(os.path.abspath(__file__))
scene = heptaplan.load_scene(os.path.join(here, "..", "paper_case_1.yaml"))
result = heptaplan.plan(scene.problem, scene.options)
print(f"{result.problem}: {result.status} in {1e3 * result.timing.total_seconds:.1f} ms")
if not result.success:
    sys.exit(1)

trajectory = result.trajectory
t = np.linspace(0.0, trajectory.duration, 5)
s = trajectory.sample(t)
for i in range(len(t)):
    print(f"t = {s.time[i]:.3f} s: theta = {np.round(s.angle[i], 3)} rad, torque = {np.round(s.torque[i], 2)} N m, "
          f"tip at {np.round(s.tip[i], 3)} m")
print(f"T = {trajectory.duration:.4f} s, certified clearance {result.certificates.clearance:.6f} m, "
      f"verified: {heptaplan.verify(scene.problem, result).passed}")

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python_paper_case_1")
os.makedirs(out, exist_ok=True)
for name, figure in (("joints", heptaplan.plot.joints(result)), ("motion", heptaplan.plot.motion(scene.problem, result))):
    figure.savefig(os.path.join(out, name + ".png"), dpi=100)
    print(f"wrote {os.path.join(out, name + '.png')}")
if matplotlib.get_backend().lower() != "agg":
    plt.show()
