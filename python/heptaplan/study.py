"""Studies of scenes x seeds, in-process or on a dask.distributed cluster.

``heptaplan.study(scenes, seeds, client=None, out=None)`` plans every (scene, seed) pair and
gathers the columns of ``heptaplan study``'s study.csv, plus a ``scene`` column first. Runs
travel to the workers a few seeds of one scene at a time, and are written as soon as their task
returns: ``out`` is rewritten whole (to a temporary file, then renamed) after every run, so an
interrupted study keeps every run that came back, and a study started again with the same
``out`` skips the pairs already in it. On a cluster, a task whose worker dies is run again elsewhere (the
scheduler's own rescheduling, plus ``retries`` for errors).

From a shell::

    python3 -m heptaplan.study SCENE... --runs N [--seed S] [--scheduler tcp://HOST:PORT]
                               [--workers W] [-o OUT.csv]
"""

import argparse
import csv
import io
import os
import re
import sys
import tempfile
import time
import types
import uuid

from ._heptaplan import Result, load_scene, parse_scene, plan, study_csv_header, study_csv_row, study_table

__all__ = ["study", "main"]


_parsed_scenes = {}  # on a worker: each scene text parsed once, not once per task


def _plan_task(scene_text, source, seeds):
    """A few runs of one scene, where a worker runs them: the scene travels as text, each
    result back as result.json's text, as (seed, text) pairs."""
    scene = _parsed_scenes.get((scene_text, source))
    if scene is None:
        scene = _parsed_scenes.setdefault((scene_text, source), parse_scene(scene_text, source))
    return [(seed, plan(scene.problem, scene.options, seed=seed).to_json()) for seed in seeds]


def _chunks(tasks, workers):
    """The (scene, seed) pairs in tasks of a few seeds of one scene each: fewer, longer tasks
    cost the scheduler less, while four tasks per worker still spread the work."""
    size = max(1, min(8, len(tasks) // max(1, 4 * workers)))
    by_scene = {}
    for scene, seed in tasks:
        by_scene.setdefault(id(scene), (scene, []))[1].append(seed)
    for scene, seeds in by_scene.values():
        for i in range(0, len(seeds), size):
            yield scene, seeds[i : i + size]


class _Scene:
    """A scene of the study: its file's text (what workers parse) and its problem (what reads results)."""

    def __init__(self, path):
        self.name = os.fspath(path)
        self.scene = load_scene(self.name)
        with open(self.name, encoding="utf-8") as f:
            self.text = f.read()


def _header(scenes):
    dofs = {s.scene.problem.robot.dof for s in scenes}
    header = study_csv_header(dofs.pop())
    if dofs:  # arms of different sizes: the genes columns cannot name each joint's genes
        header = re.sub(r"_genes\([^)]*\)", "_genes", header)
    return "scene," + header


def _csv_field(text):
    out = io.StringIO()
    csv.writer(out, lineterminator="").writerow([text])
    return out.getvalue()


class _Table:
    """The study's CSV: its rows by (scene, seed), rewritten whole after every new row."""

    def __init__(self, path, header, scene_order):
        self.path, self.header, self.rows = path, header, {}
        order = {name: i for i, name in enumerate(scene_order)}
        self.key = lambda k: (order.get(k[0], len(order)), k[0], k[1])
        if path is not None and os.path.exists(path):
            self._read()

    def _read(self):
        with open(self.path, newline="", encoding="utf-8") as f:
            lines = f.read().splitlines(keepends=True)
        if not lines or lines[0] != self.header:
            raise ValueError(f"{self.path}:1: not the header of a study of these scenes; use another -o/out")
        fields = self.header.count(",") + 1
        for number, line in enumerate(lines[1:], start=2):
            row = next(csv.reader([line]))
            if len(row) != fields or not line.endswith("\n"):
                raise ValueError(f"{self.path}:{number}: expected a whole row of {fields} fields")
            self.rows[(row[0], int(row[1]))] = line

    def add(self, scene, seed, result):
        self.rows[(scene, seed)] = _csv_field(scene) + "," + study_csv_row(seed, result)
        self.write()

    def text(self):
        return self.header + "".join(self.rows[k] for k in sorted(self.rows, key=self.key))

    def write(self):
        if self.path is None:
            return
        folder = os.path.dirname(os.path.abspath(self.path))
        os.makedirs(folder, exist_ok=True)
        fd, temporary = tempfile.mkstemp(dir=folder, prefix=".study-", suffix=".csv")
        try:
            with os.fdopen(fd, "w", newline="", encoding="utf-8") as f:
                f.write(self.text())
                f.flush()
                os.fsync(f.fileno())
            os.replace(temporary, self.path)
        except BaseException:
            os.unlink(temporary)
            raise


def _typed(row):
    out = {}
    for column, text in row.items():
        if column in ("scene", "status"):
            out[column] = text
        elif text == "":
            out[column] = None
        elif "_genes" in column:
            out[column] = tuple(float(g) for g in text.split())
        elif column == "seed" or column.endswith("_generation"):
            out[column] = int(text)
        else:
            out[column] = float(text)
    return out


def _runs_in_process(tasks):
    for scene, seed in tasks:
        yield scene, seed, plan(scene.scene.problem, scene.scene.options, seed=seed)


def _runs_on(client, tasks, retries):
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    workers = max(1, len(client.scheduler_info().get("workers", {})))
    futures = {}
    for scene, seeds in _chunks(tasks, workers):
        key = f"heptaplan-{os.path.basename(scene.name)}-{seeds[0]}-{len(seeds)}-{token}"
        futures[client.submit(_plan_task, scene.text, scene.name, seeds, key=key, pure=False, retries=retries)] = (
            scene,
            seeds,
        )
    try:
        for future in as_completed(list(futures)):
            scene, seeds = futures[future]
            try:
                texts = future.result()
            except Exception as error:  # e.g. KilledWorker: the pairs stay missing, a re-run retries them
                print(f"heptaplan.study: {scene.name} seeds {seeds} failed: {error!r}", file=sys.stderr)
                continue
            for seed, text in texts:
                yield scene, seed, Result.from_json(text, scene.scene.problem)
    finally:
        client.cancel([f for f in futures if not f.done()])


class _Study:
    """The (scene, seed) pairs of a study, and its table."""

    def __init__(self, scenes, seeds, out):
        if isinstance(scenes, (str, os.PathLike)):
            scenes = [scenes]
        self.scenes = [_Scene(s) for s in scenes]
        if not self.scenes:
            raise ValueError("study: no scenes")
        self.seeds = list(range(1, seeds + 1) if isinstance(seeds, int) else seeds)
        self.out = None if out is None else os.fspath(out)
        self.table = _Table(self.out, _header(self.scenes), [s.name for s in self.scenes])

    def missing(self):
        return [(s, seed) for s in self.scenes for seed in self.seeds if (s.name, seed) not in self.table.rows]

    def runs(self, client=None, retries=2, progress=True, on_run=None):
        """Yields (scene name, seed, Result) for each run as it ends, after writing its row."""
        tasks = self.missing()
        if progress and len(tasks) < len(self.scenes) * len(self.seeds):
            print(f"heptaplan.study: {len(self.scenes) * len(self.seeds) - len(tasks)} runs already in "
                  f"{self.out}; {len(tasks)} to go", file=sys.stderr)
        self.table.write()  # valid from the start: the header, and any rows read back
        runs = _runs_in_process(tasks) if client is None else _runs_on(client, tasks, retries)
        started = time.monotonic()
        for done, (scene, seed, result) in enumerate(runs, start=1):
            if (scene.name, seed) in self.table.rows:
                continue  # counted once, however often it ran
            self.table.add(scene.name, seed, result)
            if progress:
                print(f"heptaplan.study: {done}/{len(tasks)} {scene.name} seed {seed}: {result.status} "
                      f"({1e3 * result.timing.total_seconds:.1f} ms; {time.monotonic() - started:.1f} s)",
                      file=sys.stderr)
            if on_run is not None:
                on_run(scene.name, seed, result)
            yield scene.name, seed, result

    def records(self):
        return [_typed(row) for row in csv.DictReader(io.StringIO(self.table.text()))]


def study(scenes, seeds, client=None, out=None, *, retries=2, progress=True, on_run=None):
    """Plans every scene with every seed and returns the study's rows.

    scenes: scene file paths (a single path is one scene). seeds: an iterable of seeds, or n for
    seeds 1..n. client: a dask.distributed Client to map the runs onto, or None to run them here,
    one after another. out: a CSV file, rewritten whole after every run; pairs already in it are
    skipped, so an interrupted study continues where it stopped. retries: how often the cluster
    runs a task again after it raised (a task whose worker died is rescheduled by the scheduler
    itself). progress: a line per finished run on stderr. on_run: called as
    on_run(scene, seed, result) after each run's row is written.

    Returns one dict per row of the study (every run in ``out``, earlier ones included), in the
    order of the scenes, then of the seeds: ``scene``, then study.csv's columns (seed, status,
    generations, fitnesses, genes as tuples, ..., duration and timings; None for an empty cell).
    heptaplan study's terminal table of runs is heptaplan.study_table([(seed, result), ...]).
    """
    s = _Study(scenes, seeds, out)
    for _ in s.runs(client, retries, progress, on_run):
        pass
    return s.records()


def _tables(results):
    """heptaplan study's terminal table, one per scene, of this invocation's runs."""
    by_scene = {}
    for scene, seed, result in results:
        by_scene.setdefault(scene, []).append((seed, result))
    return "".join(f"{scene}\n{study_table(sorted(runs, key=lambda r: r[0]))}" for scene, runs in by_scene.items())


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m heptaplan.study", description=__doc__.split("\n\n")[0])
    parser.add_argument("scenes", nargs="+", metavar="SCENE", help="scene files (YAML or JSON)")
    parser.add_argument("--runs", type=int, default=4, help="runs per scene (default 4)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the first run (default 1)")
    parser.add_argument("--scheduler", help="address of a dask scheduler, e.g. tcp://HOST:8786")
    parser.add_argument("--workers", type=int, default=0,
                        help="without --scheduler: start a LocalCluster of this many worker processes "
                             "(default 0: run in this process)")
    parser.add_argument("-o", "--out", default="out/study.csv",
                        help="the study's CSV, continued when it exists (default out/study.csv)")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv)
    if args.runs < 1 or args.seed < 0:
        parser.error("--runs must be >= 1 and --seed >= 0")
    client = cluster = None
    try:
        if args.scheduler or args.workers > 0:
            from distributed import Client, LocalCluster

            if args.scheduler:
                client = Client(args.scheduler)
            else:
                cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
                client = Client(cluster)
        s = _Study(args.scenes, range(args.seed, args.seed + args.runs), args.out)
        results = list(s.runs(client, progress=not args.quiet))
        sys.stdout.write(_tables(results))
        print(f"wrote {args.out}")
        if s.missing():
            print(f"heptaplan.study: {len(s.missing())} runs failed; run the same command again to retry them",
                  file=sys.stderr)
            return 1
        return 0
    except KeyboardInterrupt:
        print(f"heptaplan.study: interrupted; {args.out} holds every finished run (run again to continue)",
              file=sys.stderr)
        return 130
    except (ValueError, OSError) as error:
        print(f"heptaplan.study: {error}", file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


class _CallableModule(types.ModuleType):
    """Importing heptaplan.study by name binds the package's `study` to this module, over the
    function: calling the module calls the function, so heptaplan.study(...) works either way."""

    def __call__(self, *args, **kwargs):
        return study(*args, **kwargs)


if __name__ != "__main__":
    sys.modules[__name__].__class__ = _CallableModule
else:
    from heptaplan.study import main as importable_main  # so the tasks pickle by reference

    sys.exit(importable_main())
