"""Studies on dask.distributed: a small study on a LocalCluster of 2 workers gives one row per
run with its inputs and the summary values of that run's own result files; a study interrupted
(Ctrl-C) and restarted skips the runs it had finished; a run whose worker is killed is reported
as failed with its inputs while the other runs finish, and a restart completes it."""

import json
import os
import signal
import subprocess
import sys
import threading
import time

import pandas as pd
import pytest

import ferro
from ferro import study as fs

# Rigid-track runs of 0.3 s: each takes about a second.
_SHORT = {"run.duration": 0.3, "run.skip_time": 0.1}


@pytest.fixture(scope="module")
def run_file(examples):
    return os.path.join(examples, "manchester-vehicle1", "run.yaml")


@pytest.fixture(scope="module")
def client():
    import dask
    from distributed import Client, LocalCluster
    # A run whose worker dies is reported at once (the killed-worker test counts on it).
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
        c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def _study(run_file, speeds, name="speeds"):
    return fs.make_study(run_file, {"run.speed_kmh": {"values": speeds}}, analysis="run", overrides=_SHORT,
                         track="rigid", name=name)


def test_small_study_on_two_workers(run_file, client, tmp_path):
    frame = fs.run_study(_study(run_file, [80, 110, 140]), str(tmp_path), client=client, progress=False)
    assert list(frame.run_id) == ["run-0000", "run-0001", "run-0002"]
    assert list(frame.status) == ["ok"] * 3, frame.error.tolist()
    assert list(frame["run.speed_kmh"]) == [80, 110, 140]
    # Each row holds the summary of its own run folder.
    for _, row in frame.iterrows():
        with open(tmp_path / "runs" / row.run_id / "out" / "rigid" / "summary.json", encoding="utf-8") as f:
            summary = json.load(f)
        assert row["max_Y_over_Q"] == summary["max_Y_over_Q"]
    # The speed reached the runs: the wheel-rail forces differ.
    assert frame["max_Y_over_Q"].nunique() == 3
    # A direct run with the same values gives the same numbers.
    direct = ferro.run(run_file, out=tmp_path / "direct", overrides={**_SHORT, "run.speed_kmh": 110}, track="rigid")
    assert frame.loc[1, "max_Y_over_Q"] == direct.summary["max_Y_over_Q"]
    # The HDF5 table has the same rows.
    h5 = pd.read_hdf(tmp_path / "results.h5", "runs")
    assert list(h5.run_id) == list(frame.run_id)
    assert (h5["max_Y_over_Q"].astype(float) == frame["max_Y_over_Q"]).all()
    assert (pd.read_csv(tmp_path / "results.csv", float_precision="round_trip")["max_Y_over_Q"]
            == frame["max_Y_over_Q"]).all()


def test_default_local_cluster_runs_threads_that_give_the_numbers_of_worker_processes(run_file, client, tmp_path):
    # The default LocalCluster: one worker of two threads in this process (the runs release the GIL).
    own_client, cluster = fs._client(None, 2)
    try:
        workers = own_client.scheduler_info()["workers"]
        assert [w["nthreads"] for w in workers.values()] == [2]
        assert set(own_client.run(os.getpid).values()) == {os.getpid()}
    finally:
        own_client.close()
        cluster.close()
    # Two runs at a time in one process give exactly the numbers of separate worker processes.
    s = _study(run_file, [80, 110, 140, 170], name="threads")
    threaded = fs.run_study(s, str(tmp_path / "threads"), workers=2, progress=False)
    isolated = fs.run_study(s, str(tmp_path / "processes"), client=client, progress=False)
    assert list(threaded.status) == ["ok"] * 4, threaded.error.tolist()
    # All but the wall-clock ones (wall_seconds, real_time_factor).
    outputs = [c for c in isolated.columns
               if c not in ("run_id", "status", "error", "wall_seconds", "real_time_factor")]
    assert len(outputs) > 5
    pd.testing.assert_frame_equal(threaded[outputs], isolated[outputs])


def test_stability_diagram_study_records_both_critical_speeds(run_file, client, tmp_path):
    # The linear and nonlinear critical speeds of each grid point (here two rail inclinations),
    # as the stability diagram of that point gives them.
    diagram = {"stability_diagram": {"from_kmh": 200, "to_kmh": 280, "step_kmh": 80, "duration": 1.0}}
    s = fs.make_study(run_file, {"rail_inclination_rad": {
        "values": [0.0, 0.025], "set": ["contact.track.rails.left.inclination={}",
                                       "contact.track.rails.right.inclination={}"]}},
                      analysis="stability_diagram", overrides=diagram, track="rigid", name="diagram")
    frame = fs.run_study(s, str(tmp_path), client=client, progress=False)
    assert list(frame.status) == ["ok"] * 2, frame.error.tolist()
    direct = ferro.stability_diagram(run_file, out=tmp_path / "direct", track="rigid", overrides={
        **diagram, "contact.track.rails.left.inclination": 0.025, "contact.track.rails.right.inclination": 0.025})
    (d,) = direct.info["diagrams"]
    with open(tmp_path / "direct" / "stability_diagram.json", encoding="utf-8") as f:
        assert json.load(f)["rigid"]["nonlinear_critical_speed_kmh"] == d["nonlinear_critical_speed_kmh"]
    for key in ("linear_critical_speed_kmh", "nonlinear_critical_speed_kmh"):
        got, expected = frame.loc[1, key], d[key]
        assert (pd.isna(got) and expected is None) or got == expected, (key, got, expected)
    assert len(direct["stability_diagram"]) == 4  # two speeds, two offsets


def test_grid_and_random_draws_are_reproducible(run_file):
    parameters = {"run.speed_kmh": {"grid": {"from": 80, "to": 120, "num": 3}},
                  "run.initial_lateral_offset_mm": {"random": {"uniform": [1, 3]}}}
    a = fs.make_study(run_file, parameters, samples=2, seed=7)
    b = fs.make_study(run_file, parameters, samples=2, seed=7)
    c = fs.make_study(run_file, parameters, samples=2, seed=8)
    assert len(a.runs) == 6
    assert [r[1]["run.speed_kmh"] for r in a.runs] == [80, 80, 100, 100, 120, 120]
    assert a.runs == b.runs and a.runs != c.runs
    assert all(1 <= r[1]["run.initial_lateral_offset_mm"] <= 3 for r in a.runs)


def test_study_file_errors_name_the_line_and_key(run_file, tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(f"base: {run_file}\nanalysis: run\nparameters:\n  run.speed_kmh: {{grid: {{from: 80, to: 90}}}}\n")
    with pytest.raises(ferro.ModelError) as info:
        fs.load_study(str(path))
    assert info.value.file == str(path) and info.value.line == 3
    assert info.value.key == "parameters.run.speed_kmh.grid"
    path.write_text(f"base: {run_file}\nanalysys: run\nparameters: {{run.speed_kmh: {{values: [80]}}}}\n")
    with pytest.raises(ferro.ModelError) as info:
        fs.load_study(str(path))
    assert info.value.line == 2 and info.value.key == "analysys"


def test_restarted_study_skips_the_runs_done(run_file, client, source_dir, tmp_path):
    study_file = tmp_path / "study.yaml"
    study_file.write_text(
        f"study: restart\nbase: {run_file}\nanalysis: run\ntrack: rigid\n"
        f"overrides: {json.dumps(_SHORT)}\nparameters:\n  run.speed_kmh: {{values: [80, 90, 100, 110, 120, 130]}}\n")
    out = tmp_path / "out"
    # Started on one worker and interrupted (Ctrl-C) once its first run is recorded.
    p = subprocess.Popen([sys.executable, "-m", "ferro.study", str(study_file), "--out", str(out), "--workers", "1",
                          "--no-progress"], env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    first = out / "runs" / "run-0000" / "record.json"
    deadline = time.monotonic() + 60
    while not first.exists() and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
    assert first.exists(), p.communicate()[0]
    p.send_signal(signal.SIGINT)
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    done_before = {d: (out / "runs" / d / "record.json").stat().st_mtime_ns for d in os.listdir(out / "runs")
                   if (out / "runs" / d / "record.json").exists()}
    assert 1 <= len(done_before) < 6, "the study was not interrupted part-way"
    frame = fs.run_study(str(study_file), str(out), client=client, progress=False)
    assert list(frame.status) == ["ok"] * 6, frame.error.tolist()
    for d, mtime in done_before.items():
        assert (out / "runs" / d / "record.json").stat().st_mtime_ns == mtime, f"{d} was run again"


def test_run_on_a_killed_worker_is_reported_and_the_study_goes_on(run_file, client, tmp_path):
    study = _study(run_file, [80, 90, 100, 110], name="kill")
    result = {}
    thread = threading.Thread(target=lambda: result.update(
        frame=fs.run_study(study, str(tmp_path), client=client, progress=False)))
    thread.start()
    # Wait for a run to be executing on a worker, then kill that worker's process.
    victim = None
    deadline = time.monotonic() + 60
    while victim is None and time.monotonic() < deadline:
        for worker, keys in client.processing().items():
            started = [k for k in keys if "run-" in str(k)]
            if started:
                run_id = str(started[0]).rsplit("-", 2)[-2] + "-" + str(started[0]).rsplit("-", 1)[-1]
                if (tmp_path / "runs" / run_id).exists() and not (tmp_path / "runs" / run_id / "record.json").exists():
                    victim = worker, run_id
                    break
        time.sleep(0.02)
    assert victim is not None, "no run was seen executing"
    pid = client.run(os.getpid, workers=[victim[0]])[victim[0]]
    os.kill(pid, signal.SIGKILL)
    thread.join(timeout=120)
    frame = result["frame"]
    row = frame[frame.run_id == victim[1]].iloc[0]
    assert row.status == "failed" and "KilledWorker" in row.error
    assert row["run.speed_kmh"] == dict(study.runs)[victim[1]]["run.speed_kmh"]
    assert (frame.status == "ok").sum() >= 1
    assert all(s == "ok" or "KilledWorker" in e for s, e in zip(frame.status, frame.error))
    # Restarted, the failed runs are made and the others kept.
    client.wait_for_workers(2, timeout=60)
    again = fs.run_study(study, str(tmp_path), client=client, progress=False)
    assert list(again.status) == ["ok"] * 4, again.error.tolist()


def test_cli_hands_the_study_command_to_the_module(cli, run_file, tmp_path):
    assert "--scheduler ADDRESS" in cli("study", "--help").stdout
    # An invalid study file: exit code 2 and the file, line and key, as every input error.
    path = tmp_path / "study.yaml"
    path.write_text(f"base: {run_file}\nparameters: {{run.speed_kmh: {{values: []}}}}\n")
    r = cli("study", str(path), "--out", str(tmp_path / "out"), check=False)
    assert r.returncode == 2, r.stdout + r.stderr
    assert f"{path}:2:1: error: parameters.run.speed_kmh.values: expected a non-empty list" in r.stderr
