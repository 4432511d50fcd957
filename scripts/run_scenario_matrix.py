#!/usr/bin/env python3
"""The realistic-track scenario matrix (examples/realistic-track/README.md): both vehicles on the
straight and on R = 3000, 1200, 1000, 600 and 300 m curves with cant and clothoids, ERRI B176 low and
high irregularities and measured-like records (R = 1000 m), 50 to 200 km/h, rigid track (and, with --flexible, twelve runs on the FE
track). Every run must complete without a derailment and with physically possible forces.

  /usr/bin/python3 scripts/run_scenario_matrix.py [--ferro build/src/cli/ferro] [--out out/scenario-matrix]
      [--subset quick|full|flexible] [--flexible] [--convergence] [--jobs 2]
      [--vehicles ...] [--tracks ...] [--spectra db_low db_high]

Writes OUT/matrix.csv and OUT/matrix.md (one row per run: inputs, wall time, maxima, checks) and
each run's folder; exits 1 if a run fails or a result is implausible (wheel load above 4 Q0,
|ΣY| above 3 times the Prud'homme limit — numbers no wheel-rail pair carries without a
derailment that the run would have reported). --convergence refines one scenario's irregularity
sample spacing (0.25 → 0.05 m), output interval and integrator tolerances and writes
OUT/convergence.csv.
"""
import argparse
import concurrent.futures
import csv
import json
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples" / "realistic-track"

# track file, speed (km/h), start_s (m), duration (s): from the straight through the entry
# clothoid into the arc's constant part (tracks: examples/realistic-track/make_tracks.py).
SCENARIOS = [
    ("straight.yaml", 120, 20, 8),
    ("straight.yaml", 200, 20, 8),
    ("curve-r3000.yaml", 200, 70, 8),
    ("curve-r1200.yaml", 160, 70, 10),
    ("curve-r1000.yaml", 100, 70, 10),
    ("curve-r1000.yaml", 140, 70, 10),
    ("curve-r600.yaml", 80, 70, 10),
    ("curve-r600.yaml", 120, 70, 10),
    ("curve-r300.yaml", 50, 70, 14),
    ("curve-r300.yaml", 80, 70, 10),
]
# On R = 300 m the leading outer wheels run in permanent contact on the flange root, where the
# S1002 wheel conforms to the rail's gauge corner: Hertz's ellipse at one point jumps between the
# root and the flank there and the wheel load chatters (5-217 kN within 2 ms, docs/validation.md
# "What the chatter is"); those runs take the Kik-Piotrowski patch, which spans the conformal zone.
CONFORMAL = {"curve-r300.yaml": ("contact.contact.normal_model=kik_piotrowski",)}
# The measured-like records (data/irregularities/): their own irregularities, no spectrum variant.
MEASURED = [("curve-r1000-measured.yaml", 100, 70, 10), ("curve-r1000-measured.yaml", 140, 70, 10)]
VEHICLES = ["manchester-vehicle1", "alfa-pendular"]
SPECTRA = ["db_low", "db_high"]
# The quick subset (the test command runs it): two short runs from the straight into the arc (a
# car is placed rigidly on the track frame at start_s, so every run starts on the straight).
QUICK = [("manchester-vehicle1", "curve-r300.yaml", 80, 70, 6.0, "db_high"),
         ("alfa-pendular", "curve-r1000.yaml", 140, 70, 5.0, "db_low")]
# On the FE track (a 60 m travelling window, docs/cosim.md section 2a): the straight and every
# curve at a design speed, both vehicles, each run as long as its rigid-track twin (minutes each).
# R = 300 m with the Kik-Piotrowski patch as on rigid track (with Hertz at 1e-4 s the leading
# wheel's contact switched between one and two points from iterate to iterate and the coupled
# iterations stopped converging after 4-5 s).
FLEXIBLE = [(vehicle, track, speed, start, duration, spectrum, extra)
            for vehicle in VEHICLES
            for track, speed, start, duration, spectrum, extra in [
                ("straight.yaml", 200, 20, 8, "db_high", ()),
                ("curve-r3000.yaml", 200, 70, 8, "db_low", ()),
                ("curve-r1200.yaml", 160, 70, 10, "db_low", ()),
                ("curve-r1000.yaml", 140, 70, 10, "db_low", ()),
                ("curve-r600.yaml", 120, 70, 10, "db_low", ()),
                ("curve-r300.yaml", 80, 70, 10, "db_low", CONFORMAL["curve-r300.yaml"])]]


def run_one(ferro, out, vehicle, track, speed, start, duration, spectrum, flexibility="rigid", extra=()):
    name = f"{vehicle}_{track[:-5]}_{speed}kmh_{spectrum}_{flexibility}" + "".join(
        "_" + e.split("=")[0].split(".")[-1] + e.split("=")[1] for e in extra)
    folder = out / name
    cmd = [str(ferro), "run", str(EXAMPLES / f"{vehicle}.yaml"), "--out", str(folder), "--track", flexibility,
           "--no-plots", "--quiet",
           "--set", f"track.model={track}", "--set", f"run.speed_kmh={speed}", "--set", f"run.start_s={start}",
           "--set", f"run.duration={duration}"]
    # The spectrum and the irregularity sample spacing live in the track file (a run file's --set
    # does not reach into it): a copy with them changed, next to the results.
    spacing = [e.split("=")[1] for e in extra if e.startswith("track:sample_spacing=")]
    if spectrum not in ("db_low", "measured") or spacing:
        variant = folder.parent / f"{track[:-5]}-{spectrum}{'-ds' + spacing[0] if spacing else ''}.yaml"
        text = (EXAMPLES / track).read_text().replace("spectrum: db_low", f"spectrum: {spectrum}")
        if spacing:
            text = text.replace("sample_spacing: 0.25}", f"sample_spacing: {spacing[0]}}}")
        variant.write_text(text)
        cmd[cmd.index(f"track.model={track}")] = f"track.model={variant}"
    for e in extra:
        if not e.startswith("track:"):
            cmd += ["--set", e]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    row = {"name": name, "vehicle": vehicle, "track": track[:-5], "speed_kmh": speed, "spectrum": spectrum,
           "flexibility": flexibility, "duration_s": duration, "wall_s": round(wall, 1), "exit": p.returncode}
    summary = folder / flexibility / "summary.json"
    if summary.exists():
        s = json.loads(summary.read_text())
        q0 = min(w["static_load_Q0_N"] for w in s["wheels"].values())
        row.update({
            "completed": s["completed"],
            "t_end_s": s["t_end"],
            "max_Q_over_Q0": round(max(w["max_Q_N"] / w["static_load_Q0_N"] for w in s["wheels"].values()), 3),
            "max_abs_Y_kN": round(max(w["max_abs_Y_N"] for w in s["wheels"].values()) / 1e3, 2),
            "max_Y_over_Q": round(s["max_Y_over_Q"], 3),
            "max_unloading": round(s["max_wheel_unloading_dQ_over_Q"], 3),
            "max_SumY_kN": round(s["max_abs_track_shift_force_N"] / 1e3, 2),
            "SumY_over_limit": round(s["checks"]["track_shift_force_Prudhomme"]["max_over_limit"], 3),
            "max_abs_y_mm": round(1e3 * max(w["max_abs_m"] for w in s["wheelsets"].values()), 2),
            "carbody_ay": round(s["max_abs_carbody_lateral_acceleration"], 3),
            "limits_pass": s["limits_pass"],
            "Q0_kN": round(q0 / 1e3, 2),
        })
        en = s.get("en14363") or {}
        if en.get("wheels"):
            # Contact chatter (docs/assessment.md §7.2): the fastest wheel-load change, in Q0/s.
            row["max_Q_rate_Q0_per_s"] = round(max(w.get("Q_rate_rms_Q0_per_s", 0.0) for w in en["wheels"].values()))
            row["chatter_wheels"] = len((en.get("contact_chatter") or {}).get("wheels", []))
        c = s.get("curving") or {}
        if c.get("evaluated"):
            # The quasi-static curving table of the arc (docs/assessment.md §7.1).
            lead = next(iter(c["wheelsets"].values()))
            row.update({
                "arc_m": round(c["section"]["length_m"], 1),
                "lead_y_qst_mm": round(1e3 * lead["lateral_shift_m"], 2),
                "lead_aoa_mrad": round(1e3 * lead["angle_of_attack_rad"], 2),
                "max_Y_qst_kN": round(max(abs(w["Y_qst_N"]) for w in c["wheels"].values()) / 1e3, 2),
                "flange_share": round(max(w["flange_contact_share"] for w in c["wheels"].values()), 2),
                "SumY_qst_kN": round(c["balance"]["sum_Y_qst_N"] / 1e3, 2),
                "SumY_balance_kN": round(c["balance"]["expected_sum_Y_N"] / 1e3, 2),
            })
    else:
        row["completed"] = False
    plausible = bool(row.get("completed")) and row.get("max_Q_over_Q0", 99) < 4.0 and row.get("SumY_over_limit", 99) < 3.0
    row["plausible"] = plausible
    if not plausible:
        row["error"] = (p.stderr.strip().splitlines() or ["?"])[-1][:300]
    row["command"] = " ".join(cmd)
    return row


def add_history_differences(rows, out):
    """Largest difference of every wheel's Q and Y time history (common output times after the
    skip) from the finest irregularity sampling's, in kN: what the refinement changes."""
    import numpy as np

    def load(r):
        path = out / r["name"] / "rigid" / "wheels.csv"
        return np.genfromtxt(path, delimiter=",", names=True) if path.exists() else None

    ref_row = next((r for r in rows if r["name"].endswith("sample_spacing0.05")), None)
    ref = load(ref_row) if ref_row else None
    if ref is None:
        return
    cols = [c for c in ref.dtype.names if c.endswith("Q") and not c.endswith("_Q") or c.endswith("Y")]
    for r in rows:
        d = load(r)
        if d is None:
            continue
        t = np.intersect1d(np.round(d["t"], 6), np.round(ref["t"], 6))
        t = t[t >= 1.0]
        i = np.isin(np.round(d["t"], 6), t)
        j = np.isin(np.round(ref["t"], 6), t)
        r["max_dQ_vs_0.05m_kN"] = round(max(np.abs(d[c][i] - ref[c][j]).max() for c in cols if c.endswith("Q")) / 1e3, 3)
        r["max_dY_vs_0.05m_kN"] = round(max(np.abs(d[c][i] - ref[c][j]).max() for c in cols if c.endswith("Y")) / 1e3, 3)


def write_table(rows, out, stem):
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(out / f"{stem}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    shown = [k for k in keys if k not in ("command", "name")]
    with open(out / f"{stem}.md", "w") as f:
        f.write("| " + " | ".join(shown) + " |\n|" + "---|" * len(shown) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r.get(k, "")) for k in shown) + " |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ferro", default=str(ROOT / "build" / "src" / "cli" / "ferro"))
    ap.add_argument("--out", default=str(ROOT / "out" / "scenario-matrix"))
    ap.add_argument("--subset", choices=["quick", "full", "flexible"], default="full",
                    help="flexible: only the runs on the FE track (as --flexible adds them to the others)")
    ap.add_argument("--flexible", action="store_true", help="add the flexible-track runs (slow: minutes each)")
    ap.add_argument("--convergence", action="store_true", help="the refinement study of one scenario")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--vehicles", nargs="+", choices=VEHICLES, default=VEHICLES, help="full matrix and flexible runs: these vehicles only")
    ap.add_argument("--tracks", nargs="+", default=None, help="full matrix and flexible runs: these track files only (e.g. curve-r300.yaml)")
    ap.add_argument("--spectra", nargs="+", choices=SPECTRA, default=SPECTRA, help="full matrix: these irregularity spectra only")
    a = ap.parse_args()
    out = pathlib.Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    jobs = []
    if a.convergence:
        base = ("manchester-vehicle1", "curve-r1000.yaml", 140, 70, 6.0, "db_low")
        variants = [(), ("track:sample_spacing=0.1",), ("track:sample_spacing=0.05",), ("run.output_every=5",),
                    ("vehicle_integrator.rtol=1.0e-6", "vehicle_integrator.atol=1.0e-8")]
        for v in variants:
            jobs.append((*base[:5], base[5], "rigid", v))
    elif a.subset == "quick":
        jobs = [(*q, "rigid", CONFORMAL.get(q[1], ())) for q in QUICK]
    elif a.subset == "flexible":
        a.flexible = True
    else:
        for veh in a.vehicles:
            for track, speed, start, duration in SCENARIOS:
                if a.tracks and track not in a.tracks:
                    continue
                for spec in a.spectra:
                    jobs.append((veh, track, speed, start, duration, spec, "rigid", CONFORMAL.get(track, ())))
            for track, speed, start, duration in MEASURED:
                if not a.tracks or track in a.tracks:
                    jobs.append((veh, track, speed, start, duration, "measured", "rigid", ()))
    if a.flexible:
        jobs += [(*f[:6], "flexible", f[6]) for f in FLEXIBLE
                 if (not a.tracks or f[1] in a.tracks) and f[0] in a.vehicles]
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futures = [pool.submit(run_one, a.ferro, out, *j) for j in jobs]
        for f in concurrent.futures.as_completed(futures):
            r = f.result()
            rows.append(r)
            status = "ok" if r["plausible"] else "FAILED"
            print(f"{status:6s} {r['name']:70s} wall {r['wall_s']:6.1f} s  Q/Q0 {r.get('max_Q_over_Q0', '-')}  "
                  f"ΣY {r.get('max_SumY_kN', '-')} kN  Y/Q {r.get('max_Y_over_Q', '-')}", flush=True)
    rows.sort(key=lambda r: r["name"])
    if a.convergence:
        add_history_differences(rows, out)
    write_table(rows, out, "convergence" if a.convergence else "matrix")
    failed = [r for r in rows if not r["plausible"]]
    print(f"{len(rows) - len(failed)} passed, {len(failed)} failed")
    for r in failed:
        print(f"  {r['name']}: {r.get('error', '')}\n    {r['command']}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
