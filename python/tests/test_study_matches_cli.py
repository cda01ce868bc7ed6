"""heptaplan.study gives `heptaplan study`'s study.csv (timings aside) and its table."""

import csv
import io
import re
import subprocess
import sys

import heptaplan
from conftest import ROOT, scene_path

TIMINGS = ("path_seconds", "duration_seconds", "total_seconds")


def without_timings(text, drop_scene):
    rows = list(csv.reader(io.StringIO(text)))
    keep = [i for i, column in enumerate(rows[0]) if column not in TIMINGS and not (drop_scene and column == "scene")]
    return [[row[i] for i in keep] for row in rows]


def without_times(table):
    # The last column ("time ms") and the median wall time are timings.
    lines = [re.sub(r"\s+\S+$", "", line) for line in table.splitlines()[:-1]]
    return lines + [re.sub(r"; median wall time .*", "", table.splitlines()[-1])]


def test_study_csv_and_table_equal_the_cli_s(tmp_path, run_cli):
    done = run_cli("study", scene_path("paper_case_1"), "--runs", 5, "-o", tmp_path / "cli")
    results = []
    rows = heptaplan.study([scene_path("paper_case_1")], range(1, 6), out=tmp_path / "py.csv", progress=False,
                           on_run=lambda scene, seed, result: results.append((seed, result)))
    cli_csv = (tmp_path / "cli" / "study.csv").read_text()
    assert without_timings((tmp_path / "py.csv").read_text(), True) == without_timings(cli_csv, False)
    cli_table = done.stdout.split("wrote ")[0]
    assert without_times(heptaplan.study_table(results)) == without_times(cli_table)
    assert [r["seed"] for r in rows] == [1, 2, 3, 4, 5]
    assert rows[0]["scene"] == scene_path("paper_case_1") and rows[0]["status"] == "success"
    assert isinstance(rows[0]["path_evolved_fitness"], float) and len(rows[0]["path_evolved_genes(a6_1 a7_1 a6_2 a7_2 a6_3 a7_3)"]) == 6


def test_an_interrupted_study_resumes_without_repeating_a_run(tmp_path):
    out = tmp_path / "study.csv"
    seen = []
    heptaplan.study(scene_path("paper_case_1"), [1, 2], out=out, progress=False)
    rows = heptaplan.study(scene_path("paper_case_1"), [1, 2, 3, 4], out=out, progress=False,
                           on_run=lambda scene, seed, result: seen.append(seed))
    assert seen == [3, 4]
    assert [r["seed"] for r in rows] == [1, 2, 3, 4]
    assert len(out.read_text().splitlines()) == 5


def test_scenes_of_different_arms_share_one_table(tmp_path):
    rows = heptaplan.study([scene_path("paper_case_1"), scene_path("five_links")], 1, out=tmp_path / "s.csv",
                           progress=False)
    assert [(r["scene"], r["seed"]) for r in rows] == [(scene_path("paper_case_1"), 1), (scene_path("five_links"), 1)]
    assert len(rows[1]["path_evolved_genes"]) == 10


def test_the_command_line(tmp_path):
    done = subprocess.run([sys.executable, "-m", "heptaplan.study", scene_path("free_space"), "--runs", "2",
                           "-o", str(tmp_path / "s.csv")], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert "success 2/2" in done.stdout and "Warning" not in done.stderr
    assert done.stderr.count("heptaplan.study: ") == 2  # a progress line per run
    bad = subprocess.run([sys.executable, "-m", "heptaplan.study", str(tmp_path / "missing.yaml")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "missing.yaml" in bad.stderr
