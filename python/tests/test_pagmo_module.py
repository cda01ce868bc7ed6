"""pagmo runs in the module heptaplan_pagmo, loaded from the build tree or an install when a pagmo
optimizer is selected and not before; without it, such a plan raises RuntimeError naming where it looked."""

import os
import subprocess
import sys

from conftest import scene_path

# Each case runs in a fresh interpreter: a module, once loaded, stays for the life of the process.
PROGRAM = """
import heptaplan, sys
def mapped(part):
    return any(part in line for line in open("/proc/self/maps"))
scene = heptaplan.load_scene(sys.argv[1])
options = scene.options
options.path.optimizer = "paper-ga"
heptaplan.plan(scene.problem, options)
print("after paper-ga:", mapped("libpagmo"), mapped("heptaplan_pagmo"))
options.path.optimizer = "sade"
try:
    print("sade:", heptaplan.plan(scene.problem, options).status)
except RuntimeError as e:
    print("sade raised:", e)
print("after sade:", mapped("libpagmo"), mapped("heptaplan_pagmo"))
"""


def run(env=None):
    done = subprocess.run([sys.executable, "-c", PROGRAM, scene_path("paper_case_1")], capture_output=True,
                          text=True, env={**os.environ, **(env or {})}, check=True)
    return done.stdout


def test_pagmo_is_loaded_when_a_pagmo_optimizer_is_selected_and_not_before():
    out = run()
    assert "after paper-ga: False False" in out
    assert "sade: success" in out
    assert "after sade: True True" in out


def test_without_the_module_a_pagmo_plan_raises_naming_where_it_looked(tmp_path):
    missing = str(tmp_path / "heptaplan_pagmo.so")
    out = run({"HEPTAPLAN_PAGMO_MODULE": missing})
    assert "after paper-ga: False False" in out
    assert "sade raised: planner.optimizer sade runs in heptaplan's pagmo module" in out
    assert missing + " ($HEPTAPLAN_PAGMO_MODULE): no such file" in out
    assert "after sade: False False" in out
