"""Loading models and running the analyses of ferro from Python.

Every function here calls the C++ library through ferro._core, which makes the same calls as
the `ferro` CLI (analyses/analyses.h): the same reader, the same overrides, the same engines and the
same result writers. A run writes the CLI's result files into its folder (``out``, or a fresh
temporary folder) and the Result reads them back as pandas DataFrames with the CSV files'
columns, so nothing is computed twice and the numbers are those of the CLI.

Units are SI (m, s, N, rad, kg) unless a name carries its unit (speed_kmh, lateral_mm); the
CSV headers and docs/model-format.md give each column's.
"""

import json
import os
import tempfile
import warnings as _warnings

from . import _core
from .errors import ModelError

__all__ = [
    "load", "Model", "Result", "RunResult", "read_table", "format_overrides",
    "track_static", "track_dynamic", "mbs", "contact", "conicity", "run", "critical_speed",
]

_KINDS = ("track", "mbs", "contact", "run")


def _yaml_value(value):
    """A Python value as the YAML text of a --set value (flow style: lists and maps inline)."""
    import yaml
    text = yaml.safe_dump(value, default_flow_style=True, allow_unicode=True).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")]
    return text.strip()


def format_overrides(overrides):
    """Overrides as the CLI's "key.path=value" strings.

    ``overrides``: None, a dict {"run.speed_kmh": 120, ...} (values become YAML), or a list of
    "key.path=value" strings as given to --set.
    """
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{key}={_yaml_value(value)}" for key, value in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(o) for o in overrides]


class Model:
    """A model read and validated by the C++ reader: a track model, a multibody model, a contact
    case or a run file (with the vehicle, contact case and track it names, compiled).

    Attributes:
        kind: "track", "mbs", "contact" or "run".
        path: the file, or the name given to a model built from a dict.
        resolved: the resolved file (every key with its value, defaults included), as the CLI
            echoes it.
        warnings: list of dicts (file, line, column, key, message) of the reader's warnings.
    """

    def __init__(self, kind, path, core, overrides, track="file", deployment="file"):
        self.kind = kind
        self.path = path
        self._core = core
        self.overrides = list(overrides)
        self.track = track
        self.deployment = deployment
        self.resolved = core.resolved
        self.warnings = core.warnings
        for w in self.warnings:
            _warnings.warn(f"{w['file']}:{w['line']}: warning: {w['key']}: {w['message']}", stacklevel=3)

    def __repr__(self):
        return f"ferro.Model({self.kind!r}, {self.path!r})"


def load(source, overrides=None, kind=None, base_dir=None, name=None, track="file", deployment="file"):
    """Reads a model file, or builds one from a dict, with the C++ reader.

    Args:
        source: a path to a YAML model file, or a dict with a model file's content (it is
            written as YAML text and read by the same reader; relative file names in it are
            resolved against ``base_dir``).
        overrides: as ``--set``: a dict {"key.path": value} or a list of "key.path=value".
        kind: "track", "mbs", "contact" or "run"; None: told from the top-level keys, as
            ``ferro check`` does (``bodies``: multibody, ``wheelset``: contact case, ``vehicle``:
            run file, anything else: track model).
        base_dir: for a dict, the folder its file names are relative to (default: the current
            directory).
        name: for a dict, the name messages give it (default "<dict>").
        track, deployment: for a run file, as the CLI's --track (file, flexible, rigid, both)
            and --deployment (file, in_process, mapped).

    Returns:
        Model.

    Raises:
        ModelError: with file, line, column, key, expected and got of the first problem and
            every problem in ``diagnostics``.
    """
    if isinstance(source, Model):
        if overrides:
            raise ModelError(f"{source.path}: error: overrides: a loaded Model cannot take overrides; "
                             "expected a path or a dict, got a Model")
        return source
    sets = format_overrides(overrides)
    if isinstance(source, dict):
        import yaml
        text = yaml.safe_dump(source, sort_keys=False, allow_unicode=True)
        path = name or "<dict>"
        base = os.path.abspath(base_dir or os.getcwd())
    else:
        path = os.fspath(source)
        try:
            with open(path, encoding="utf-8") as f:
                file_text = f.read()
        except OSError as e:
            raise ModelError(f"{path}: error: cannot read the model file ({e.strerror}); expected an existing "
                             f"YAML file, got '{path}'") from None
        text, base = None, ""
    kind = kind or _core.model_kind(text if text is not None else file_text)
    if kind not in _KINDS:
        raise ModelError(f"{path}: error: kind: expected one of {{{', '.join(_KINDS)}}}, got '{kind}'")
    if kind == "track":
        core = _core.load_track(path, text, base, sets)
    elif kind == "mbs":
        core = _core.load_mbs(path, text, base, sets)
    elif kind == "contact":
        core = _core.load_contact(path, text, base, sets)
    else:
        core = _core.load_run(path, text, base, sets, track, deployment)
    return Model(kind, path, core, sets, track, deployment)


def _model(source, overrides, kind, **run_choices):
    model = load(source, overrides, kind=kind, **run_choices)
    if model.kind != kind:
        raise ModelError(f"{model.path}: error: expected a {kind} model file, got a {model.kind} model file")
    return model


def _out_dir(out, prefix):
    if out is None:
        return tempfile.mkdtemp(prefix=f"ferro-{prefix}-")
    os.makedirs(out, exist_ok=True)
    return os.fspath(out)


def read_table(path):
    """A CSV result file as a pandas DataFrame with the file's columns (leading "#" lines, the
    echo some files start with, skipped)."""
    import pandas as pd
    skip = 0
    with open(path, encoding="utf-8") as f:
        for line in f:
            if not line.startswith("#"):
                break
            skip += 1
    return pd.read_csv(path, skiprows=skip)


def _read_json(path):
    if not os.path.exists(path):
        return {}
    with open(path, encoding="utf-8") as f:
        return json.load(f)


class Result:
    """The results of one analysis in its folder.

    Attributes:
        dir: the folder with the CLI's result files.
        summary: dict, the analysis' summary.json (or the returned figures when it writes none).
        info: dict of the figures the CLI prints (timings, counts).

    ``result["wheelsets"]`` (or ``result.table("wheelsets")``) is the DataFrame of
    wheelsets.csv, with its columns; ``result.array("wheelsets")`` the same as a numpy record
    array (``a["t"]``); ``result.tables`` lists the CSV files there are.
    """

    def __init__(self, directory, summary=None, info=None):
        self.dir = directory
        self.summary = summary if summary is not None else _read_json(os.path.join(directory, "summary.json"))
        self.info = info or {}
        self._cache = {}

    @property
    def tables(self):
        """Names of the CSV files of the folder (and of its vehicle/ subfolder as "vehicle/...")."""
        names = []
        for sub in ("", "vehicle"):
            d = os.path.join(self.dir, sub)
            if os.path.isdir(d):
                names += [os.path.join(sub, f[:-4]) if sub else f[:-4] for f in sorted(os.listdir(d))
                          if f.endswith(".csv")]
        return names

    def table(self, name):
        """The DataFrame of <name>.csv (e.g. "wheelsets", "vehicle/bodies")."""
        if name not in self._cache:
            path = os.path.join(self.dir, name + ".csv")
            if not os.path.exists(path):
                raise KeyError(f"no table '{name}' in {self.dir}; there are: {', '.join(self.tables)}")
            self._cache[name] = read_table(path)
        return self._cache[name]

    __getitem__ = table

    def array(self, name):
        """The table <name> as a numpy record array (columns by name, e.g. a["t"])."""
        return self.table(name).to_records(index=False)

    def __repr__(self):
        return f"ferro.Result({self.dir!r}, tables={self.tables})"


class RunResult(Result):
    """The results of a vehicle–track run: one Result per track model in ``tracks``
    ("flexible", "rigid"), each with wheelsets, wheels, axles, carbody, rails (and
    vehicle/bodies, vehicle/forces, vehicle/energy) and its summary.json as ``summary``.

    With one track model, ``result["wheelsets"]`` and ``result.summary`` are that model's.
    ``completed`` is False if a run stopped (derailment, divergence); its files hold the run
    up to then and its summary the failure.
    """

    def __init__(self, directory, runs):
        self.tracks = {}
        self.completed = True
        for label, completed, summary_json in runs:
            self.tracks[label] = Result(os.path.join(directory, label), json.loads(summary_json))
            self.completed = self.completed and completed
        only = next(iter(self.tracks.values())) if len(self.tracks) == 1 else None
        super().__init__(directory, only.summary if only else {k: r.summary for k, r in self.tracks.items()})
        self._only = only

    def table(self, name):
        if self._only is None:
            raise KeyError(f"this run has the track models {list(self.tracks)}: use result.tracks[label][{name!r}]")
        return self._only.table(name)

    __getitem__ = table

    @property
    def tables(self):
        return self._only.tables if self._only else []


def _progress(progress):
    """The callback given to the core: progress(done, total) or None."""
    if progress is None or callable(progress):
        return progress
    raise TypeError("progress: expected a callable progress(done, total) or None")


def track_static(model, out=None, overrides=None):
    """Static analysis of the flexible track, K u = f for gravity and the static loads (the CLI's
    ``ferro track-static``).

    Args:
        model: a track model file, dict or Model.
        out: the result folder (created; default a temporary folder).
        overrides: as --set, e.g. {"static_loads[0].s": 250.3}.

    Returns:
        Result with ``summary`` (summary.json: maximum downward displacements in m, loaded
        points, timings in s) and the table "nodes" (nodes.csv: node positions and displacements
        ux, uy, uz in m and rotations rx, ry, rz in rad, frame W).
    """
    m = _model(model, overrides, "track")
    out = _out_dir(out, "track-static")
    info = _core.track_static(m._core, out)
    return Result(out, info=info)


def track_dynamic(model, out=None, overrides=None, progress=None):
    """The flexible track under moving loads (``ferro track-dynamic``): Newmark / HHT-α /
    generalised-α time integration of the dynamic_analysis section.

    Args:
        progress: progress(step, steps), called about ten times a second; returning False stops
            the run (the results so far stay written).

    Returns:
        Result with ``summary`` (dofs, steps, time_step in s, step_ms_mean in ms, iterations)
        and the table "history" (history.csv: t in s, deflection under each load in m, the
        chosen points, pad and foundation forces in N).
    """
    m = _model(model, overrides, "track")
    out = _out_dir(out, "track-dynamic")
    summary = json.loads(_core.track_dynamic(m._core, out, _progress(progress)))
    return Result(out, summary)


def mbs(model, out=None, overrides=None, progress=None):
    """A multibody model on its own (``ferro mbs``): static equilibrium if asked, then CVODE to
    simulation.t_end.

    Args:
        progress: progress(t, t_end) in simulated seconds.

    Returns:
        Result with ``summary`` (summary.json) and the tables "bodies" (positions in m, angles
        in rad, velocities, accelerations), "forces" (force in N, deflection in m, energy in J),
        "joints" (reactions in N and N m, frame W) and "energy" (J).
    """
    m = _model(model, overrides, "mbs")
    out = _out_dir(out, "mbs")
    info = _core.mbs(m._core, out, _progress(progress))
    return Result(out, info=info)


def contact(case, out=None, overrides=None):
    """Wheel–rail contact sweep (``ferro contact``) over lateral displacements and yaw angles.

    Returns:
        Result with the tables "contact_sweep" (per step and wheel: contact positions in mm,
        contact angle, rolling radius, Hertz semi-axes, normal and creep forces in N),
        "rolling_radius_difference" and "profiles"; ``info`` has steps, contacts, wall_seconds
        and the text the CLI prints.
    """
    m = _model(case, overrides, "contact")
    out = _out_dir(out, "contact")
    info = _core.contact(m._core, out)
    return Result(out, summary={}, info=info)


def conicity(case, out=None, overrides=None):
    """Equivalent conicity tan γe versus amplitude by the method of EN 15302 (``ferro
    conicity``).

    Returns:
        Result with the tables "conicity" (amplitude in mm, equivalent conicity) and
        "rolling_radius_difference" (Δr in mm against y in mm).
    """
    m = _model(case, overrides, "contact")
    out = _out_dir(out, "conicity")
    info = _core.conicity(m._core, out)
    return Result(out, summary={}, info=info)


def _executable():
    """The `ferro` program a mapped run starts as its track program."""
    return os.environ.get("FERRO_EXECUTABLE") or _core.cli_path


def run(model, out=None, overrides=None, track="file", deployment="file", progress=None, force=False,
        resume=False):
    """A railway vehicle on the track (``ferro run``): the multibody vehicle with online wheel–rail
    contact on the flexible FE track (co-simulated) and/or rigid track.

    Args:
        model: a run file, dict or Model (its vehicle, contact and track files are read too).
        overrides: as --set, e.g. {"run.speed_kmh": 120, "run.duration": 2}.
        track: file (track.run_on), flexible, rigid or both (the CLI's --track).
        deployment: file, in_process or mapped (the CLI's --deployment).
        progress: progress(t, duration) in simulated seconds of the run on each track model.
        force: remove the results of another track model an earlier run left in ``out``
            (flexible/ before a rigid-only run; the CLI's --force). Without it such a folder is an
            InputError; the run's own result folders and out/*.png are always cleared first.
        resume: continue the interrupted run in ``out`` (the same model and overrides) from its
            last checkpoint (run.checkpoint_every; the CLI's --resume): the results are those of
            an uninterrupted run, and a track model already completed is kept.

    Returns:
        RunResult; its summary (summary.json) has the hunting metrics per wheelset, the maxima
        of Y/Q, ΣY in N, ΔQ/Q, the carbody accelerations in m/s² and the checks.
    """
    m = _model(model, overrides, "run", track=track, deployment=deployment)
    out = _out_dir(out, "run")
    runs = _core.run(m._core, out, _progress(progress), _executable(), force, resume)
    return RunResult(out, runs)


def critical_speed(model, out=None, overrides=None, track="file", progress=None):
    """The critical speed by bisection over short runs (``ferro critical-speed``; the
    critical_speed section of the run file: from_kmh, to_kmh, resolution_kmh, duration in s,
    lateral_offset_mm).

    Returns:
        Result with ``summary`` (critical_speed.json), ``info["searches"]`` (per track model:
        found, critical_speed_kmh, highest_stable_kmh, note) and the table "critical_speed"
        (critical_speed.csv, one row per run).
    """
    m = _model(model, overrides, "run", track=track)
    out = _out_dir(out, "critical-speed")
    searches = _core.critical_speed(m._core, out, _progress(progress), _executable())
    return Result(out, _read_json(os.path.join(out, "critical_speed.json")), info={"searches": searches})


def stability_diagram(model, out=None, overrides=None, track="file", progress=None):
    """The bifurcation diagram of the hunting motion (``ferro stability-diagram``; the
    stability_diagram section of the run file: from_kmh, to_kmh, step_kmh, duration in s,
    small_offset_mm, large_offset_mm): at every speed one run from the small and one from the
    large lateral offset.

    Returns:
        Result with ``summary`` (stability_diagram.json), ``info["diagrams"]`` (per track model:
        linear_critical_speed_kmh, the first speed whose small-offset run does not decay, and
        nonlinear_critical_speed_kmh, the same from the large offset; None above the range) and
        the table "stability_diagram" (stability_diagram.csv, one row per run). Without
        ``progress`` the two runs of a speed run together on rigid track (two cores).
    """
    m = _model(model, overrides, "run", track=track)
    out = _out_dir(out, "stability-diagram")
    diagrams = _core.stability_diagram(m._core, out, None if progress is None else _progress(progress), _executable())
    return Result(out, _read_json(os.path.join(out, "stability_diagram.json")), info={"diagrams": diagrams})


def test_zone(runs, out=None, track=None):
    """The EN 14363 simplified statistical evaluation of a test zone (``ferro test-zone``;
    docs/assessment.md §5.5): the runs are the zone's sections (the same vehicle and speed on
    track sections of one kind, e.g. realisations of one irregularity spectrum). Per quantity
    ((Y/Q)_2m, (ΣY)_2m, Q_max, the car body's ÿ* and z̈*) the estimate mean + k·std dev over the
    sections (k = 3 running safety and track loading, 2.2 ride; UNVERIFIED constants) against its
    limit.

    Args:
        runs: at least 2 run folders (paths, or the RunResult / Result of ``ferro.run``) or
            summary.json files.
        track: "rigid" or "flexible" for run folders that have both.

    Returns:
        Result with ``summary`` (test_zone.json: per quantity section_values, mean, std_dev, k,
        estimate, limit, pass; all_pass) and the table "test_zone" (one row per section).
    """
    paths = [os.fspath(r.dir if isinstance(r, Result) else r) for r in runs]
    out = _out_dir(out, "test-zone")
    _core.test_zone(paths, out, track or "")
    return Result(out, _read_json(os.path.join(out, "test_zone.json")))
