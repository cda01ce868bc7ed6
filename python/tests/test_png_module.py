"""cairo runs in the module heptaplan_png, loaded by the first PNG drawn and not before; without
it, write_report(..., png=True) raises RuntimeError naming where it looked and writes nothing."""

import os
import subprocess
import sys

from conftest import scene_path

# Each case runs in a fresh interpreter: a module, once loaded, stays for the life of the process.
PROGRAM = """
import heptaplan, os, sys
def mapped(part):
    return any(part in line for line in open("/proc/self/maps"))
scene = heptaplan.load_scene(sys.argv[1])
result = heptaplan.plan(scene.problem, scene.options)
heptaplan.write_report(os.path.join(sys.argv[2], "svg"), scene.problem, result)
print("after the SVGs:", mapped("libcairo"), mapped("heptaplan_png"))
folder = os.path.join(sys.argv[2], "png")
try:
    written = heptaplan.write_report(folder, scene.problem, result, png=True)
    print("png wrote:", sorted(os.path.basename(str(f)) for f in written if str(f).endswith(".png")))
except RuntimeError as e:
    print("png raised:", e)
print("after the PNGs:", mapped("libcairo"), mapped("heptaplan_png"), os.path.exists(folder))
"""


def run(tmp_path, env=None):
    done = subprocess.run([sys.executable, "-c", PROGRAM, scene_path("paper_case_1"), str(tmp_path)],
                          capture_output=True, text=True, env={**os.environ, **(env or {})}, check=True)
    return done.stdout


def test_cairo_is_loaded_by_the_first_png_and_not_before(tmp_path):
    out = run(tmp_path)
    assert "after the SVGs: False False" in out
    assert "png wrote: ['joints.png', 'motion.png', 'search.png']" in out
    assert "after the PNGs: True True True" in out


def test_without_the_module_pngs_raise_naming_where_it_looked(tmp_path):
    missing = str(tmp_path / "heptaplan_png.so")
    out = run(tmp_path, {"HEPTAPLAN_PNG_MODULE": missing})
    assert "after the SVGs: False False" in out
    assert "png raised: PNG figures are drawn by heptaplan's PNG module" in out
    assert missing + " ($HEPTAPLAN_PNG_MODULE): no such file" in out
    assert "after the PNGs: False False False" in out
