"""Studies: many runs of one base model with some of its values varied, on dask.distributed.

A study names a base model (a run file, track model, ...), the analysis to run on it, fixed
overrides, and the parameters to vary, each by its --set key path:

    study: primary-yaw-stiffness                  # a name (the output table's title)
    base: ../examples/manchester-vehicle1/run.yaml  # relative to the study file
    analysis: run         # run | critical_speed | stability_diagram | track_static | track_dynamic | mbs | contact | conicity
    track: rigid          # run, critical_speed, stability_diagram: file | flexible | rigid | both
    overrides: {run.duration: 1.0}                # the same for every run
    parameters:           # each: values (a list), grid (from, to, num: evenly spaced) or random
      run.speed_kmh: {values: [80, 120, 160]}
      run.initial_lateral_offset_mm: {random: {uniform: [1, 5]}}
      k_yaw:                # a name of your own, with the overrides it sets ({} is the value)
        grid: {from: 5000, to: 40000, num: 4}
        set: ["vehicle.model.force_elements[0].stiffness=[160000, 160000, 430000, 0, 0, {}]",
              "vehicle.model.force_elements[1].stiffness=[160000, 160000, 430000, 0, 0, {}]"]
    samples: 10           # random draws per grid point (needed when a parameter is random)
    seed: 1               # of the random draws (numpy's default_rng)
    outputs: [max_Y_over_Q, wheelsets.W1.frequency_hz]   # summary values kept (default: all)
    plot: {contour: critical_speed_kmh, x: <key>, y: <key>}  # optional, a matplotlib PNG

A parameter's name is the --set key path it sets, unless it has ``set:``, a list of
"key.path=text" overrides in which ``{}`` is replaced by the value (one value applied to several
keys, or inside a list). The runs are the Cartesian product of the values and grid parameters, times ``samples`` random
draws (uniform: [low, high], normal: [mean, std], integers: [low, high), choice: [a, b, ...]),
drawn up front in a fixed order so that a restarted study draws the same values.

Results in the output folder: runs/<id>/ (each run's folder, with the CLI's files and
record.json), results.csv and results.h5 (PyTables, key "runs"): one row per run with run_id,
status (ok, failed), error, wall_seconds, the inputs and the summary values. A restarted study
skips the runs whose record.json says ok. A run that raises, or whose worker process dies, is
recorded as failed with its inputs and the error; the others go on. The local cluster runs in
threads of this process by default (the runs release the GIL), in worker processes with
``processes=True``.

Command line: ``ferro study STUDY --out DIR [--scheduler ADDRESS] [--workers N] [--processes]`` (or
``/usr/bin/python3 -m ferro.study``).
"""

import argparse
import hashlib
import itertools
import json
import math
import os
import sys
import time

import yaml

from .errors import FerroError, ModelError

__all__ = ["Study", "load_study", "run_study", "main"]

ANALYSES = ("run", "critical_speed", "stability_diagram", "track_static", "track_dynamic", "mbs", "contact",
            "conicity")
_STUDY_KEYS = ("study", "description", "base", "analysis", "track", "overrides", "parameters", "samples", "seed",
               "outputs", "plot")


class Study:
    """A study: the base model, the analysis, the fixed overrides and the runs' inputs.

    Attributes:
        name: str. base: absolute path of the base model. analysis: one of ANALYSES.
        track: for run and critical_speed, as --track. overrides: dict of fixed overrides.
        parameters: list of parameter key paths, in the table's order.
        runs: list of (run_id, {key path: value}).
        outputs: list of summary keys kept (None: all). plot: dict or None.
    """

    def __init__(self, name, base, analysis, runs, parameters, overrides=None, track="file", outputs=None,
                 plot=None, templates=None):
        self.name = name
        self.base = base
        self.analysis = analysis
        self.runs = runs
        self.parameters = parameters
        self.overrides = dict(overrides or {})
        self.track = track
        self.outputs = outputs
        self.plot = plot
        self.templates = dict(templates or {})

    def run_overrides(self, inputs):
        """The overrides of one run, as "key.path=value": the fixed ones, then each parameter's."""
        from .api import format_overrides
        sets = format_overrides(self.overrides)
        for key, value in inputs.items():
            if key in self.templates:
                text = format_overrides({"_": value})[0][2:]
                sets += [t.replace("{}", text) for t in self.templates[key]]
            else:
                sets += format_overrides({key: value})
        return sets


def _err(where, key, message):
    return ModelError(f"{where}: error: {key}: {message}")


def _grid_values(where, key, spec):
    if not isinstance(spec, dict) or not {"from", "to", "num"} <= set(spec):
        raise _err(where, key, f"expected grid: {{from: <number>, to: <number>, num: <integer >= 1>}}, got {spec!r}")
    num = spec["num"]
    if not isinstance(num, int) or num < 1:
        raise _err(where, key + ".num", f"expected an integer >= 1, got {num!r}")
    a, b = float(spec["from"]), float(spec["to"])
    return [a] if num == 1 else [a + (b - a) * i / (num - 1) for i in range(num)]


def _draw(rng, where, key, spec):
    """One random draw of a parameter; `spec` is {uniform|normal|integers|choice: [...]}."""
    if not isinstance(spec, dict) or len(spec) != 1:
        raise _err(where, key, f"expected one of {{uniform: [low, high], normal: [mean, std], integers: [low, high], "
                               f"choice: [a, b, ...]}}, got {spec!r}")
    (kind, args), = spec.items()
    if kind == "uniform" and len(args) == 2:
        return float(rng.uniform(args[0], args[1]))
    if kind == "normal" and len(args) == 2:
        return float(rng.normal(args[0], args[1]))
    if kind == "integers" and len(args) == 2:
        return int(rng.integers(args[0], args[1]))
    if kind == "choice" and len(args) >= 1:
        return args[int(rng.integers(0, len(args)))]
    raise _err(where, key, f"expected one of {{uniform: [low, high], normal: [mean, std], integers: [low, high], "
                           f"choice: [a, b, ...]}}, got {spec!r}")


def make_study(base, parameters, analysis="run", overrides=None, track="file", samples=None, seed=0,
               outputs=None, plot=None, name="study", where="<study>"):
    """A Study from Python values (the fields of a study file; see the module's docstring).

    ``parameters``: {key path: {"values": [...]} | {"grid": {...}} | {"random": {...}}}.
    Raises ModelError for an invalid field, naming it.
    """
    import numpy as np
    if analysis not in ANALYSES:
        raise _err(where, "analysis", f"expected one of {{{', '.join(ANALYSES)}}}, got '{analysis}'")
    if track not in ("file", "flexible", "rigid", "both"):
        raise _err(where, "track", f"expected one of {{file, flexible, rigid, both}}, got '{track}'")
    if not isinstance(parameters, dict) or not parameters:
        raise _err(where, "parameters", f"expected a map of key path to values, grid or random, got {parameters!r}")
    fixed, random, templates = [], [], {}
    for key, spec in parameters.items():
        k = f"parameters.{key}"
        if isinstance(spec, dict) and "set" in spec:
            spec = dict(spec)
            sets = spec.pop("set")
            if not isinstance(sets, list) or not all(isinstance(t, str) and "=" in t and "{}" in t for t in sets):
                raise _err(where, k + ".set", f"expected a list of \"key.path=text\" with {{}} for the value, "
                                              f"got {sets!r}")
            templates[key] = sets
        if not isinstance(spec, dict) or len(spec) != 1 or next(iter(spec)) not in ("values", "grid", "random"):
            raise _err(where, k, f"expected one of {{values: [...], grid: {{from, to, num}}, random: {{...}}}} "
                                 f"(and optionally set: [...]), got {spec!r}")
        (how, arg), = spec.items()
        if how == "values":
            if not isinstance(arg, list) or not arg:
                raise _err(where, k + ".values", f"expected a non-empty list, got {arg!r}")
            fixed.append((key, arg))
        elif how == "grid":
            fixed.append((key, _grid_values(where, k + ".grid", arg)))
        else:
            random.append((key, arg))
    if random and not (isinstance(samples, int) and samples >= 1):
        raise _err(where, "samples", f"expected an integer >= 1 (random parameters are drawn 'samples' times), "
                                     f"got {samples!r}")
    draws = samples if random else 1
    rng = np.random.default_rng(seed)
    runs = []
    for point in itertools.product(*[values for _, values in fixed]):
        for _ in range(draws):
            inputs = {key: value for (key, _), value in zip(fixed, point)}
            for key, spec in random:
                inputs[key] = _draw(rng, where, f"parameters.{key}.random", spec)
            runs.append((f"run-{len(runs):04d}", inputs))
    return Study(name, os.path.abspath(base), analysis, runs, [k for k, _ in fixed] + [k for k, _ in random],
                 overrides, track, outputs, plot, templates)


def load_study(path):
    """Reads a study file (YAML). Raises ModelError with the file, line and key of a problem."""
    try:
        with open(path, encoding="utf-8") as f:
            node = yaml.compose(f)
    except OSError as e:
        raise ModelError(f"{path}: error: cannot read the study file ({e.strerror})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
        raise ModelError(f"{path}{line}: error: not valid YAML ({getattr(e, 'problem', e)})") from None
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f) or {}
    lines = {}
    if node is not None and isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            lines[k.value] = (k.start_mark.line + 1, k.start_mark.column + 1)
    where = lambda key: f"{path}:{lines[key][0]}:{lines[key][1]}" if key in lines else path  # noqa: E731
    if not isinstance(data, dict):
        raise ModelError(f"{path}: error: expected a map of study keys, got {type(data).__name__}")
    for key in data:
        if key not in _STUDY_KEYS:
            raise _err(where(key), key, f"unknown key; expected one of {{{', '.join(_STUDY_KEYS)}}}, got '{key}'")
    for key in ("base", "parameters"):
        if key not in data:
            raise ModelError(f"{path}: error: missing required key '{key}'")
    base = os.path.join(os.path.dirname(os.path.abspath(path)), data["base"])
    if not os.path.exists(base):
        raise _err(where("base"), "base", f"expected an existing model file, got '{data['base']}'")
    # Each field is checked by make_study, which names the key; cite its line.
    try:
        return make_study(base, data["parameters"], data.get("analysis", "run"), data.get("overrides"),
                          data.get("track", "file"), data.get("samples"), data.get("seed", 0), data.get("outputs"),
                          data.get("plot"), data.get("study", os.path.splitext(os.path.basename(path))[0]), path)
    except ModelError as e:
        top = (e.key or "").split(".")[0]
        if top in lines:
            raise ModelError(str(e).replace(f"{path}: error:", f"{where(top)}: error:", 1)) from None
        raise


def _flatten(value, prefix, out):
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(v, f"{prefix}.{k}" if prefix else str(k), out)
    elif isinstance(value, (bool, int, float, str)) or value is None:
        out[prefix] = value


def _summary_values(analysis, result):
    """The scalar values of a run's summary, flattened to "a.b.c" keys."""
    out = {}
    if analysis == "critical_speed":
        searches = result.info["searches"]
        for s in searches:
            prefix = "" if len(searches) == 1 else s["track"] + "."
            for k in ("critical_speed_kmh", "highest_stable_kmh", "found", "note"):
                out[prefix + k] = s[k]
    elif analysis == "stability_diagram":
        diagrams = result.info["diagrams"]
        for d in diagrams:
            prefix = "" if len(diagrams) == 1 else d["track"] + "."
            for k in ("linear_critical_speed_kmh", "nonlinear_critical_speed_kmh"):
                out[prefix + k] = d[k]
    elif analysis in ("contact", "conicity"):
        _flatten({k: v for k, v in result.info.items() if k != "text"}, "", out)
    else:
        _flatten(result.summary, "", out)
        _flatten({k: v for k, v in result.info.items()}, "", out)
    return out


def _inputs_key(study, inputs):
    """A digest of what a run is made from, so that a restart never mixes two studies' runs."""
    text = json.dumps([study.base, study.analysis, study.track, study.run_overrides(inputs)], default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def execute_run(base, analysis, track, sets, run_id, inputs, run_dir, inputs_key):
    """Runs one point of a study (on a dask worker) and writes its record.json.

    Returns the record: run_id, status ("ok" or "failed"), error, wall_seconds, inputs,
    outputs. An exception of the run is recorded, not raised.
    """
    import ferro
    os.makedirs(run_dir, exist_ok=True)
    start = time.monotonic()
    record = {"run_id": run_id, "inputs_key": inputs_key, "inputs": inputs, "outputs": {}, "error": ""}
    try:
        function = getattr(ferro, analysis)
        kwargs = {"track": track} if analysis in ("run", "critical_speed", "stability_diagram") else {}
        result = function(base, out=os.path.join(run_dir, "out"), overrides=sets, **kwargs)
        record["outputs"] = _summary_values(analysis, result)
        completed = getattr(result, "completed", True)
        record["status"] = "ok" if completed else "failed"
        if not completed:
            record["error"] = "; ".join(str(r.summary.get("failure", "")) for r in result.tracks.values()
                                        if r.summary.get("failure"))
    except Exception as e:  # noqa: BLE001 - a failed run is recorded with its inputs, not raised
        record["status"] = "failed"
        record["error"] = f"{type(e).__name__}: {e}"
    record["wall_seconds"] = time.monotonic() - start
    with open(os.path.join(run_dir, "record.json.tmp"), "w", encoding="utf-8") as f:
        json.dump(record, f, indent=1, default=str)
    os.replace(os.path.join(run_dir, "record.json.tmp"), os.path.join(run_dir, "record.json"))
    return record


def _read_record(run_dir, inputs_key):
    path = os.path.join(run_dir, "record.json")
    try:
        with open(path, encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    return record if record.get("inputs_key") == inputs_key else None


class _ProgressBar:
    """A one-line progress bar on stderr: runs done of all, failed, elapsed and remaining time."""

    def __init__(self, total, skipped, enabled=True, stream=None):
        self.total, self.done, self.failed = total, skipped, 0
        self.skipped = skipped
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.start = time.monotonic()
        self.show()

    def update(self, record):
        self.done += 1
        self.failed += record["status"] != "ok"
        self.show()

    def show(self):
        if not self.enabled:
            return
        fraction = self.done / self.total if self.total else 1.0
        elapsed = time.monotonic() - self.start
        new = self.done - self.skipped
        remaining = elapsed * (self.total - self.done) / new if new > 0 else float("nan")
        bar = "#" * int(round(30 * fraction))
        self.stream.write(f"\r[{bar:<30}] {self.done}/{self.total} runs, {self.failed} failed"
                          f"{f', {self.skipped} done before' if self.skipped else ''}, elapsed {elapsed:.0f} s, "
                          f"remaining {remaining:.0f} s   ")
        if self.done >= self.total:
            self.stream.write("\n")
        self.stream.flush()


def _client(scheduler, workers, processes=False):
    """A dask client: of the scheduler at `scheduler`, else of a LocalCluster on this machine
    (returned too, to be closed). The LocalCluster is one worker of `workers` threads in this
    process by default: a run releases the GIL, so the threads run in parallel and the cluster
    starts in about 0.2 s instead of about 1 s for worker processes. With `processes`, it is
    `workers` single-threaded worker processes instead: a run that crashes its process then
    takes only its worker down, not the study."""
    import dask
    from distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    if not processes:
        cluster = LocalCluster(n_workers=1, threads_per_worker=n, processes=False, dashboard_address=":0")
        return Client(cluster), cluster
    # A worker that dies is replaced by its nanny and its run retried once more, then reported.
    dask.config.set({"distributed.scheduler.allowed-failures": 1})
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0")
    return Client(cluster), cluster


def _table(study, records):
    import pandas as pd
    rows = []
    for run_id, inputs in study.runs:
        record = records.get(run_id, {"status": "not_run", "error": "", "wall_seconds": float("nan"), "outputs": {}})
        row = {"run_id": run_id, "status": record["status"], "error": record.get("error", ""),
               "wall_seconds": record.get("wall_seconds", float("nan"))}
        row.update(inputs)
        outputs = record.get("outputs", {})
        keys = study.outputs if study.outputs is not None else list(outputs)
        for key in keys:
            row[key] = outputs.get(key)
        rows.append(row)
    return pd.DataFrame(rows)


def _write_table(frame, out_dir):
    frame.to_csv(os.path.join(out_dir, "results.csv"), index=False)
    h5 = frame.copy()
    # PyTables stores a column of one type: mixed ones (a value or None) become text.
    for column in h5.columns:
        if h5[column].dtype == object:
            h5[column] = h5[column].map(lambda v: "" if v is None or (isinstance(v, float) and math.isnan(v))
                                        else str(v))
    h5.to_hdf(os.path.join(out_dir, "results.h5"), key="runs", mode="w", format="table")


def run_study(study, out_dir, scheduler=None, workers=None, progress=True, client=None, processes=False):
    """Runs a study on dask.distributed and writes its table.

    Args:
        study: a Study, or the path of a study file.
        out_dir: the output folder (created); runs/<id>/ per run, results.csv, results.h5.
        scheduler: the address of a running dask scheduler ("tcp://host:8786"); None: a
            LocalCluster on this machine that runs `workers` runs at a time (default: the cores).
        processes: the LocalCluster's workers are processes (a run that crashes its process
            is reported and the study goes on) instead of threads of this process (faster to
            start; a crash ends the study, and a restart skips the runs done).
        client: an existing distributed.Client to use instead.
        progress: draw the progress bar on stderr.

    Returns:
        pandas.DataFrame, the table (one row per run; status "ok" or "failed").
    """
    from distributed import as_completed
    if not isinstance(study, Study):
        study = load_study(study)
    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    with open(os.path.join(out_dir, "study.json"), "w", encoding="utf-8") as f:
        json.dump({"study": study.name, "base": study.base, "analysis": study.analysis, "track": study.track,
                   "overrides": study.overrides, "parameters": study.parameters, "runs": study.runs}, f, indent=1,
                  default=str)
    records, todo = {}, []
    for run_id, inputs in study.runs:
        run_dir = os.path.join(out_dir, "runs", run_id)
        key = _inputs_key(study, inputs)
        previous = _read_record(run_dir, key)
        if previous is not None and previous["status"] == "ok":
            records[run_id] = previous
        else:
            todo.append((run_id, inputs, run_dir, key))
    bar = _ProgressBar(len(study.runs), len(records), progress)
    if todo:
        own_client, own_cluster = (None, None) if client is not None else _client(scheduler, workers, processes)
        client = client or own_client
        try:
            futures = {}
            for run_id, inputs, run_dir, key in todo:
                future = client.submit(execute_run, study.base, study.analysis, study.track, study.run_overrides(inputs),
                                       run_id,
                                       inputs, os.path.abspath(run_dir), key, key=f"ferro-{key}-{run_id}", pure=False)
                futures[future] = (run_id, inputs)
            for future in as_completed(list(futures)):
                run_id, inputs = futures[future]
                if future.status == "finished":
                    record = future.result()
                else:
                    # The worker died (KilledWorker) or the task could not run: report it.
                    error = future.exception()
                    record = {"run_id": run_id, "inputs": inputs, "status": "failed", "outputs": {},
                              "error": f"{type(error).__name__}: {error}", "wall_seconds": float("nan")}
                records[run_id] = record
                bar.update(record)
                if record["status"] != "ok" and progress:
                    sys.stderr.write(f"\n{run_id} failed with inputs {inputs}: {record['error']}\n")
        finally:
            if own_client is not None:
                own_client.close()
            if own_cluster is not None:
                own_cluster.close()
    frame = _table(study, records)
    _write_table(frame, out_dir)
    if study.plot:
        from .plots import plot_study
        plot_study(frame, study.plot, os.path.join(out_dir, f"{study.plot.get('name', 'map')}.png"), study.name)
    return frame


def main(argv=None):
    """`ferro study STUDY --out DIR [--scheduler ADDRESS] [--workers N] [--processes]`; exit code 0 when every run
    is ok, 1 when some failed, 2 for invalid input."""
    parser = argparse.ArgumentParser(
        prog="ferro study",
        description="Run a study: the runs of a base model with some values varied (values, grids, random draws), "
                    "on dask.distributed (a LocalCluster on this machine, or --scheduler). Writes DIR/results.csv "
                    "and DIR/results.h5 (one row per run: inputs, status, summary values) and DIR/runs/<id>/; a "
                    "restart skips the runs already done. Study file format: docs/python.md.")
    parser.add_argument("study", metavar="STUDY", help="study file (YAML)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="address of a running dask scheduler, e.g. "
                        "tcp://10.0.0.5:8786 (default: a LocalCluster on this machine)")
    parser.add_argument("--workers", type=int, metavar="N", help="runs at a time on the LocalCluster (default: the cores)")
    parser.add_argument("--processes", action="store_true",
                        help="LocalCluster of worker processes (a run that crashes its process is reported and the "
                             "study goes on) instead of worker threads in this process (the default: faster to start)")
    parser.add_argument("--no-progress", action="store_true", help="do not draw the progress bar")
    args = parser.parse_args(argv)
    try:
        frame = run_study(args.study, args.out, args.scheduler, args.workers, not args.no_progress,
                          processes=args.processes)
    except ModelError as e:
        sys.stderr.write(f"{e}\n")
        return 2
    except FerroError as e:
        sys.stderr.write(f"ferro: {e}\n")
        return 1
    failed = frame[frame.status != "ok"]
    print(f"{len(frame) - len(failed)} of {len(frame)} runs ok; table: {args.out}/results.csv, results.h5")
    for _, row in failed.iterrows():
        inputs = {k: row[k] for k in frame.columns if k not in ("run_id", "status", "error", "wall_seconds")
                  and k in _study_parameters(args.out)}
        print(f"  {row.run_id} failed with {inputs}: {row.error}")
    return 0 if failed.empty else 1


def _study_parameters(out_dir):
    with open(os.path.join(out_dir, "study.json"), encoding="utf-8") as f:
        return json.load(f)["parameters"]


if __name__ == "__main__":
    sys.exit(main())
