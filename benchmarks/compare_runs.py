#!/usr/bin/env python3
"""Compares two `ferro run` result folders of the same case (a reference path and a faster one)
against the speed work's accuracy criteria (docs/performance.md, "Rigid track"):

  wheelset lateral displacement y: max |Δy| over the time history ≤ 0.01 mm;
  wheel loads Q: max |ΔQ| ≤ 0.5 % of the largest |Q|, and each wheel's max Q within 0.5 %;
  lateral forces Y: max |ΔY| ≤ 2 % of the largest |Y|, and each wheel's max |Y| within 2 %;
  hunting decay rate (summary.json, per wheelset): within 2 %.

Usage: compare_runs.py REFERENCE_DIR NEW_DIR    (exit 1 when a criterion fails)
"""
import csv
import json
import math
import sys


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    cols = {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(head)}
    return cols


def main(ref_dir, new_dir):
    ok = True

    def report(name, value, limit, unit):
        nonlocal ok
        good = value <= limit
        ok = ok and good
        print(f"  {name:<44} {value:11.4g} {unit:<3} (limit {limit:g}) {'ok' if good else 'FAIL'}")

    ws_ref, ws_new = read(f"{ref_dir}/wheelsets.csv"), read(f"{new_dir}/wheelsets.csv")
    wh_ref, wh_new = read(f"{ref_dir}/wheels.csv"), read(f"{new_dir}/wheels.csv")
    n = min(len(ws_ref["t"]), len(ws_new["t"]))
    if len(ws_ref["t"]) != len(ws_new["t"]):
        print(f"  frames differ: {len(ws_ref['t'])} vs {len(ws_new['t'])}")
        ok = False
    dy = max(max(abs(a - b) for a, b in zip(ws_ref[c][:n], ws_new[c][:n])) for c in ws_ref if c.endswith(".y"))
    report("wheelset y: max |Δy| over the history", 1e3 * dy, 0.01, "mm")
    for q, limit in (("Q", 0.5), ("Y", 2.0)):
        cols = [c for c in wh_ref if c.endswith("." + q)]
        scale = max(max(abs(v) for v in wh_ref[c]) for c in cols)
        diff = max(max(abs(a - b) for a, b in zip(wh_ref[c][:n], wh_new[c][:n])) for c in cols)
        report(f"{q}: max |Δ{q}| / max |{q}| over the history", 100 * diff / scale, limit, "%")
        worst = 0.0
        for c in cols:
            m_ref, m_new = max(abs(v) for v in wh_ref[c]), max(abs(v) for v in wh_new[c])
            worst = max(worst, abs(m_new - m_ref) / max(m_ref, 1e-30))
        report(f"{q}: worst wheel's max |{q}|, relative change", 100 * worst, limit, "%")
    s_ref = json.load(open(f"{ref_dir}/summary.json"))
    s_new = json.load(open(f"{new_dir}/summary.json"))
    worst = 0.0
    for name, m in s_ref.get("wheelsets", {}).items():
        a, b = m.get("decay_rate_per_s"), s_new["wheelsets"][name].get("decay_rate_per_s")
        if a is None or b is None or not math.isfinite(a) or a == 0.0:
            continue
        worst = max(worst, abs(b - a) / abs(a))
    report("hunting decay rate, worst wheelset", 100 * worst, 2.0, "%")
    for key in ("wall_seconds", "vehicle_rhs_evaluations"):
        if key in s_ref and key in s_new:
            print(f"  {key}: {s_ref[key]} -> {s_new[key]}")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
