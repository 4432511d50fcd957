"""Speed of the Python module against the CLI, and of a study on a 2-worker LocalCluster
against the same runs one after the other (docs/performance.md, "Python module and studies").

Usage (from the repository, after scripts/setup.sh or a build):
    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_module_bench.py [--repeats 5]

1. Overhead: the same rigid-track run (Manchester vehicle 1, --set run.duration=DURATION) by
   `ferro run ... --quiet --no-plots` (wall time of the process) and by ferro.run (wall time
   of the call: reading the model, the run, reading summary.json; the interpreter start and the
   import of ferro are not counted), median of --repeats each, alternating.
2. Study speed-up: 8 rigid-track runs at 8 speeds, one after the other with ferro.run in this
   process, and as `run_study(..., workers=2)` as a user calls it: on the default LocalCluster
   (one worker of 2 threads in this process), timed whole (the cluster's start and close, the
   runs, their record files and the table), then the same on a LocalCluster of 2 single-threaded
   worker processes (`processes=True`). The tables of the two must hold the same numbers. The
   modules a study imports (distributed, pandas, tables: once per Python process, like the
   import of ferro) are imported before the timing; their import time, measured in a fresh
   interpreter, is printed beside it.
"""

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import ferro
from ferro import study

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUN = os.path.join(ROOT, "examples", "manchester-vehicle1", "run.yaml")


def timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def children_cpu():
    """CPU seconds (user + system) of the child processes waited for: less disturbed than wall
    time by other work on a shared machine."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def overhead(executable, duration, repeats, scratch):
    sets = {"run.duration": duration, "run.skip_time": 0.1}
    cli_args = [executable, "run", RUN, "--track", "rigid", "--quiet", "--no-plots"]
    cli_args += [f"--set={k}={v}" for k, v in sets.items()]
    cli, py, cli_cpu, py_cpu = [], [], [], []
    for i in range(repeats):
        out = os.path.join(scratch, f"cli{i}")
        t0, c0 = time.perf_counter(), children_cpu()
        subprocess.run(cli_args + ["--out", out], check=True, capture_output=True)
        cli.append(time.perf_counter() - t0)
        cli_cpu.append(children_cpu() - c0)
        out = os.path.join(scratch, f"py{i}")
        t0, c0 = time.perf_counter(), time.process_time()
        ferro.run(RUN, out=out, overrides=sets, track="rigid")
        py.append(time.perf_counter() - t0)
        py_cpu.append(time.process_time() - c0)
    return cli, py, cli_cpu, py_cpu


def import_seconds():
    """Wall time to import what a study needs on top of ferro, in a fresh interpreter."""
    code = "import time; t = time.perf_counter(); import distributed, pandas, tables; print(time.perf_counter() - t)"
    runs = [float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
            for _ in range(3)]
    return statistics.median(runs)


def speedup(duration, scratch):
    import distributed  # noqa: F401 - imported before the timing, see import_seconds
    import pandas  # noqa: F401
    import tables  # noqa: F401
    speeds = [60, 80, 100, 120, 140, 160, 180, 200]
    sets = {"run.duration": duration, "run.skip_time": 0.1}
    sequential = timed(lambda: [ferro.run(RUN, out=os.path.join(scratch, f"seq{v}"),
                                          overrides={**sets, "run.speed_kmh": v}, track="rigid") for v in speeds])
    load = os.getloadavg()[0]
    s = study.make_study(RUN, {"run.speed_kmh": {"values": speeds}}, overrides=sets, track="rigid")
    tables = {}
    threads = timed(lambda: tables.update(
        threads=study.run_study(s, os.path.join(scratch, "threads"), workers=2, progress=False)))
    processes = timed(lambda: tables.update(
        processes=study.run_study(s, os.path.join(scratch, "processes"), workers=2, progress=False, processes=True)))
    clock = ("run_id", "status", "error", "wall_seconds", "real_time_factor")
    outputs = [c for c in tables["threads"].columns if c not in clock]
    same = tables["threads"][outputs].equals(tables["processes"][outputs])
    return sequential, threads, processes, same, (load + os.getloadavg()[0]) / 2


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--duration", type=float, default=2.0, help="s of simulated time per run")
    parser.add_argument("--executable", default=os.environ.get("FERRO_EXECUTABLE") or ferro._core.cli_path)
    args = parser.parse_args()
    scratch = tempfile.mkdtemp(prefix="ferro-bench-")
    print(f"load average at the start: {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    try:
        cli, py, cli_cpu, py_cpu = overhead(args.executable, args.duration, args.repeats, scratch)
        med = statistics.median
        print(f"overhead: one rigid run of {args.duration} s, median of {args.repeats} (wall; CPU user + system)")
        print(f"  ferro run (process)   {med(cli):7.3f} s wall  {med(cli_cpu):7.3f} s CPU   "
              f"wall: {', '.join(f'{t:.3f}' for t in cli)}")
        print(f"  ferro.run (call)      {med(py):7.3f} s wall  {med(py_cpu):7.3f} s CPU   "
              f"wall: {', '.join(f'{t:.3f}' for t in py)}")
        print(f"  Python over CLI       {100 * (med(py) - med(cli)) / med(cli):+7.2f} % wall  "
              f"{100 * (med(py_cpu) - med(cli_cpu)) / med(cli_cpu):+7.2f} % CPU")
        sequential, threads, processes, same, load = speedup(args.duration, scratch)
        print(f"study: 8 rigid runs of {args.duration} s (load average meanwhile about {load:.1f} on "
              f"{os.cpu_count()} cores); each study timed whole, its LocalCluster's start and close included")
        print(f"  one after the other                 {sequential:7.2f} s")
        print(f"  run_study, 2 worker threads         {threads:7.2f} s   speed-up {sequential / threads:5.2f} x")
        print(f"  run_study, 2 worker processes       {processes:7.2f} s   speed-up {sequential / processes:5.2f} x")
        print(f"  the two tables hold the same numbers: {same}")
        imports = import_seconds()
        print(f"  imports of distributed, pandas, tables (once per process, not in the above): {imports:.2f} s; "
              f"counted, the speed-ups are {sequential / (threads + imports):.2f} x and "
              f"{sequential / (processes + imports):.2f} x")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
