#!/usr/bin/python3
"""Expected values of bulk-box.yaml from mass conservation and the geometry alone (no
simulation): the bed's mass from the stems' count, tube section, length and wall density;
bulk density = mass / (area (height_at_zero - travel)) with the travel of stroke.csv at the end
of the compression (the plate holds still in the hold phase).
Run: /usr/bin/python3 machines/bulk-box/expected_bulk.py"""
import math

count, length = 60, 0.1                   # stems, m
D, t, wall_density = 0.0035, 0.0005, 1500.0   # m, m, kg/m^3
area, h0 = 0.0484, 0.035                  # m^2 (0.22 x 0.22 m inside), m (plate face at z = 0.035)
travel = 0.025                            # m: stroke.csv's last position, reached at 0.26 s

R, Ri = D / 2, D / 2 - t
mass = count * wall_density * math.pi * (R * R - Ri * Ri) * length
print(f"mass of the bed            {mass:.9g} kg")
print(f"density before pressing    {mass / (area * h0):.9g} kg/m^3 (plate at position 0)")
print(f"final density              {mass / (area * (h0 - travel)):.9g} kg/m^3 (travel {travel} m)")
# The compression ends at the first whole step past 0.26 s - dt/2 (adaptive steps of at most
# 1.04e-4 s in the shipped file): the travel is within 0.05 m/s x dt/2 = 2.6e-6 m of 0.025 m,
# 2.6e-4 of the final height 0.010 m (with `auto`, dt = 2.169e-5 s: 5.4e-7 m, 5.4e-5).
