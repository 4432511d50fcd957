#!/usr/bin/python3
"""Writes example_vertical_profile.csv: a small record in Ferro's measured-irregularity format
(docs/model-format.md, "Irregularity files"). It is NOT a measurement: it is made here, from a
few sinusoids and one dipped joint, so that it can be shipped without licence questions, and it
looks like what a recording car reports (a vertical profile in mm every 0.25 m).

Sample run (from this folder):  /usr/bin/python3 make_example_record.py
"""
import math

from irregularity_record import write_record

LENGTH = 120.0   # m
SPACING = 0.25   # m
# (wavelength m, amplitude mm, phase rad): long waves dominate, as in real track.
WAVES = [(37.0, 1.2, 0.3), (17.5, 0.6, 2.1), (8.3, 0.35, 4.0), (3.9, 0.15, 1.2)]
JOINT_S, JOINT_DEPTH, JOINT_WIDTH = 61.2, 1.5, 0.8  # a dipped joint: m, mm (down), m


def value_mm(s):
    v = sum(a * math.sin(2 * math.pi * s / lam + p) for lam, a, p in WAVES)
    v -= JOINT_DEPTH * math.exp(-0.5 * ((s - JOINT_S) / JOINT_WIDTH) ** 2)
    # Starts and ends at 0 over 5 m, so the record joins the design geometry without a step.
    edge = min(1.0, s / 5.0, (LENGTH - s) / 5.0)
    return v * 0.5 * (1 - math.cos(math.pi * edge))


def main():
    write_record("example_vertical_profile.csv",
                 ["Ferro example irregularity record (synthetic, made by make_example_record.py; CC0).",
                  "Component: vertical profile (mean of both rails), up positive. 0.25 m spacing."],
                 LENGTH, SPACING, value_mm)

if __name__ == "__main__":
    main()
