#!/usr/bin/python3
"""Extracts the per-patch results of CONTACT's Manchester A-2.2 reference outputs into CSV.

Usage: scripts/extract_contact_a22.py GIT_DIR OUT_DIR
GIT_DIR is a clone of github.com/eve70a/CONTACT; the files read are examples/mbench_a22_left.ref_out,
examples/mbench_a22_right.ref_out and examples/mbench_a22_kpec.ref_out at HEAD. Only numbers are
copied (data/contact/manchester_a22/README.md)."""
import re
import subprocess
import sys


def parse(text):
    cases = []
    for block in re.split(r"\n Case +\d+\n", text)[1:]:
        lines = block.splitlines()
        case = {"patches": [], "dx": None}
        for i, line in enumerate(lines):
            if line.strip().startswith("DX ") and "DS" in line:
                case["dx"] = [float(v) for v in lines[i + 1].split()[:2]]
            if "FX(TR)" in line and "FZ(TR)" in line:
                case["fz_total"] = float(lines[i + 1].split()[2])
            if line.strip().startswith("S_WS"):
                v = lines[i + 1].split()
                case["y_ws"] = float(v[1])
                case["yaw_ws"] = float(v[4])
            if "----- DATA FOR CONTACT PATCH" in line:
                case["patches"].append({})
            p = case["patches"][-1] if case["patches"] else None
            if p is None:
                continue
            if "YCP(R)" in line:
                v = lines[i + 1].split()
                p.update(ycp_tr=float(v[1]), zcp_tr=float(v[2]), delta=float(v[3]), ycp_r=float(v[4]), zcp_r=float(v[5]))
            if "YCP(W)" in line:
                v = lines[i + 1].split()
                p.update(ycp_w=float(v[1]))
            if line.split()[:2] == ["FN", "FX"]:
                p["fn"] = float(lines[i + 1].split()[0])
            if "PMAX" in line:
                p["pmax"] = float(lines[i + 1].split()[-1])
            if "NCON" in line:
                p["ncon"] = int(lines[i + 1].split()[1])
        cases.append(case)
    # Discretisation is printed once per file (kept for the later cases).
    dx = None
    for c in cases:
        dx = c["dx"] or dx
        c["dx"] = dx
    return cases


def write(cases, path, source):
    with open(path, "w") as f:
        f.write(f"# CONTACT (E.A.H. Vollebregt), {source} @d431cdbd, Manchester A-2.2, one row per contact patch\n")
        f.write("# y_ws_mm,yaw_mrad: wheelset pose; ycp_rail_mm, zcp_rail_mm: contact reference point in the rail profile;\n")
        f.write("# ycp_wheel_mm: in the wheel profile; delta_rad: contact angle (DELTCP(TR)); fn_N; pmax_MPa;\n")
        f.write("# area_mm2 = NCON * DX * DS (elements in contact times the element area)\n")
        f.write("case,y_ws_mm,yaw_mrad,patch,ycp_rail_mm,zcp_rail_mm,ycp_wheel_mm,delta_rad,fn_N,pmax_MPa,ncon,area_mm2,fz_total_N\n")
        for k, c in enumerate(cases):
            for j, p in enumerate(c["patches"]):
                area = p["ncon"] * c["dx"][0] * c["dx"][1]
                f.write(f"{k + 1},{c['y_ws']:.4f},{c['yaw_ws'] * 1e3:.4f},{j + 1},{p['ycp_r']:.4f},{p['zcp_r']:.4f},"
                        f"{p['ycp_w']:.4f},{p['delta']:.4f},{p['fn']:.6g},{p['pmax']:.4g},{p['ncon']},{area:.3f},"
                        f"{c['fz_total']:.6g}\n")


def main():
    git_dir, out = sys.argv[1], sys.argv[2]
    for name in ("left", "right", "kpec"):
        src = f"examples/mbench_a22_{name}.ref_out"
        text = subprocess.run(["git", "--git-dir", git_dir, "show", f"HEAD:{src}"], check=True,
                              capture_output=True, text=True).stdout
        write(parse(text), f"{out}/contact_a22_{name}.csv", src)


if __name__ == "__main__":
    main()
