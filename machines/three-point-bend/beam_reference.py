#!/usr/bin/env python3
"""Writes beam-theory.csv, the golden curve of three-point-bend.yaml, from beam theory alone.

Simply supported beam, central load: F = 48 E I / L^3 * w (physics.md §1), w the deflection
under the nose. Once the nose touches the straw (at position 0) w = -nose.position, so the
sensors.csv curve nose.fz (the straw pushes the nose up: fz > 0) against nose.position is
  nose.fz = -48 E I / L^3 * nose.position.
E = 5 GPa, D = 3.5 mm, t = 0.5 mm: I = pi/4 (R^4 - Ri^4) = 5.4487e-12 m^4, L = 0.08 m (span).
The ramp goes to -1.5 mm; the reference stops at -1.4 mm, inside the recorded range.

Run: python3 machines/three-point-bend/beam_reference.py  (rewrites beam-theory.csv)
"""
import math
import os

E, D, T, L = 5.0e9, 0.0035, 0.0005, 0.08
R, RI = D / 2, D / 2 - T
I = math.pi / 4 * (R**4 - RI**4)
K = 48 * E * I / L**3  # N/m

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "beam-theory.csv"), "w") as out:
    out.write("nose.position,nose.fz\n")
    for k in range(29):
        x = -0.00005 * k
        out.write(f"{x:.6g},{-K * x:.6g}\n")
print(f"48 E I / L^3 = {K:.5g} N/m; wrote beam-theory.csv (29 samples, 0 to -1.4 mm)")
