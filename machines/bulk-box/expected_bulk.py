#!/usr/bin/python3
"""Expected values of bulk-box.yaml from mass conservation and the geometry alone (no
simulation): the bed's mass from the stems' count, tube section, length and wall density;
bulk density = mass / (area (height_at_zero - travel)) with the travel of the ramp over the
compression (the plate holds still in the hold phase).
Run: /usr/bin/python3 machines/bulk-box/expected_bulk.py"""
import math

count, length = 70, 0.08                  # stems, m
D, t, wall_density = 0.0035, 0.0005, 1500.0   # m, m, kg/m^3
area, h0 = 0.0144, 0.048                  # m^2 (0.12 x 0.12 m inside), m (plate face at z = 0.048)
velocity, compress = 0.1, 0.3             # m/s, s: travel 0.03 m

R, Ri = D / 2, D / 2 - t
mass = count * wall_density * math.pi * (R * R - Ri * Ri) * length
travel = velocity * compress
print(f"mass of the bed            {mass:.9g} kg")
print(f"density before pressing    {mass / (area * h0):.9g} kg/m^3 (plate at position 0)")
print(f"final density              {mass / (area * (h0 - travel)):.9g} kg/m^3 (travel {travel} m)")
# The compression ends at the first whole step past 0.3 s - dt/2 (dt = 6.869e-5 s): the travel
# is within v dt/2 = 3.4e-6 m of 0.03 m, 1.9e-4 of the final height 0.018 m.
