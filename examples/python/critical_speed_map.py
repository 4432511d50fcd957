"""A critical-speed map: the critical speed over a grid of two parameters, as a contour plot.

Sample runs:
    /usr/bin/python3 examples/python/critical_speed_map.py --out out/crit-map
    /usr/bin/python3 examples/python/critical_speed_map.py --out out/crit-map-quick --num 2 --duration 1.5 --to-kmh 200 --resolution-kmh 50

Description:
    Reads the study file critical_speed_map.yaml (rail inclination x secondary yaw stiffness of
    the Manchester benchmark vehicle 1 on rigid track; the same file runs with `ferro study`),
    runs one critical-speed search (`ferro critical-speed`: bisection over short runs) per grid
    point on dask.distributed, and draws OUT/critical_speed_map.png: filled contours of the
    critical speed in km/h, with crosses where no critical speed was found in the range.
    --num, --duration (s per run) and --resolution-kmh shrink the study for a quick look.
"""

import argparse
import os

from ferro import study  # noqa: E402
from ferro.plots import contour_map  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="out/crit-map")
    parser.add_argument("--scheduler", help="address of a running dask scheduler (default: a LocalCluster)")
    parser.add_argument("--workers", type=int, help="runs at a time on the LocalCluster (default: the cores)")
    parser.add_argument("--num", type=int, help="grid points per parameter (default: the study file's)")
    parser.add_argument("--duration", type=float, help="s per run of the searches (default: the study file's)")
    parser.add_argument("--resolution-kmh", type=float, help="the searches' resolution (default: the study file's)")
    parser.add_argument("--to-kmh", type=float, help="the searches' highest speed (default: the study file's)")
    args = parser.parse_args()

    # 1. The study file; a smaller study if asked (the same keys, fewer points, shorter runs).
    s = study.load_study(os.path.join(HERE, "critical_speed_map.yaml"))
    search = dict(s.overrides["critical_speed"])
    search.update({k: v for k, v in (("duration", args.duration), ("resolution_kmh", args.resolution_kmh),
                                              ("to_kmh", args.to_kmh)) if v})
    s.overrides["critical_speed"] = search
    if args.num:
        import yaml
        with open(os.path.join(HERE, "critical_speed_map.yaml"), encoding="utf-8") as f:
            data = yaml.safe_load(f)
        for spec in data["parameters"].values():
            if "grid" in spec:
                spec["grid"]["num"] = args.num
            else:
                spec["values"] = spec["values"][: args.num]
        s = study.make_study(s.base, data["parameters"], s.analysis, s.overrides, s.track, outputs=s.outputs,
                             plot=None, name=s.name)

    # 2. One critical-speed search per grid point, on dask.distributed.
    table = study.run_study(s, args.out, scheduler=args.scheduler, workers=args.workers)
    print(table[["run_id", *s.parameters, "critical_speed_kmh", "status"]].to_string(index=False))

    # 3. The contour plot of the critical speed over the grid.
    path = contour_map(table, "secondary_yaw_stiffness_Nm_per_rad", "rail_inclination_rad", "critical_speed_kmh",
                       os.path.join(args.out, "critical_speed_map.png"), s.name, "critical speed (km/h)")
    print(f"map: {path}; table: {args.out}/results.csv")


if __name__ == "__main__":
    main()
