"""Shared fixtures: the repository, the CLI built beside the module, and the bundled scenes.

ctest runs this suite with PYTHONPATH=build/python and HEPTAPLAN_CLI=the heptaplan binary.
"""

import os
import shutil
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")


def scene_path(name):
    return os.path.join(EXAMPLES, name + ".yaml")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("HEPTAPLAN_CLI") or shutil.which("heptaplan") or os.path.join(ROOT, "build", "heptaplan")
    if not os.path.exists(path):
        pytest.fail("the heptaplan CLI is needed: set HEPTAPLAN_CLI (ctest does)")
    return path


@pytest.fixture(scope="session")
def run_cli(cli):
    def run(*args, check=True):
        done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        if check and done.returncode not in (0, 1):
            raise AssertionError(f"heptaplan {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
        return done

    return run
