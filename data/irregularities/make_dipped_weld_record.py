#!/usr/bin/python3
"""Writes dipped_weld_vertical_profile.csv: one dipped weld on otherwise smooth rail, in Ferro's
measured-irregularity format (docs/model-format.md, "Irregularity files"), for the P2-type wheel
load of a wheel rolling over it. Made here, not measured (CC0).

The weld at s = WELD_S dips both rails in a V: the profile falls at slope ALPHA over HALF_LENGTH
into the weld and rises again, a change of slope 2 ALPHA there (Jenkins et al. 1974 describe a
dipped joint by that total angle 2α; 4 mrad is a moderate dipped weld), sampled every 0.05 m so
that the V is resolved at the wheel's contact (the irregularity interpolation is a C² spline
through the samples: the V's corner is rounded over about one spacing).

Sample run (from this folder):  /usr/bin/python3 make_dipped_weld_record.py
"""
from irregularity_record import write_record

LENGTH = 400.0      # m
SPACING = 0.05      # m
WELD_S = 200.0      # m
ALPHA = 2.0e-3      # rad, each side (2α = 4 mrad)
HALF_LENGTH = 0.5   # m: the dip is ALPHA · HALF_LENGTH = 1.0 mm deep


def value_mm(s):
    x = abs(s - WELD_S)
    return -1e3 * ALPHA * (HALF_LENGTH - x) if x < HALF_LENGTH else 0.0


def main():
    write_record("dipped_weld_vertical_profile.csv",
                 ["Ferro irregularity record (synthetic, made by make_dipped_weld_record.py; CC0): one dipped weld,",
                  f"a V of 2 alpha = {2e3 * ALPHA:.1f} mrad, {1e3 * ALPHA * HALF_LENGTH:.2f} mm deep, at s = {WELD_S:.1f} m.",
                  "Component: vertical profile (both rails), up positive. 0.05 m spacing."],
                 LENGTH, SPACING, value_mm)

if __name__ == "__main__":
    main()
