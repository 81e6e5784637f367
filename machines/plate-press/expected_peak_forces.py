#!/usr/bin/env python3
"""Independent expected values for the `expect:` blocks of the plate-press scenarios.

Not a simulation: the force follows from the contact laws' own data and statics.

A straw of length L lies along x between two flat plates. The top plate closes by Delta
(the cycles profile's largest amplitude; earlier cycles go less deep, so at Delta both contacts
are on their virgin curve again, monotone loading of a flat contact). Each plate contact has the
same force per length law f(d) over the whole length L, and the straw's cross-section moves as
a rigid body between them, so

    d_top + d_bottom = Delta,        L f(d_bottom) = L f(d_top) + W,

W being the straw's weight (mass scaling included: it rests on the bottom plate). The top
plate's load cell reads F = L f(d_top). Without gravity this is the rule F = L f_v(Delta / 2).

- plastic law (wheat-steel.yaml `loading.curve`): on the plateau between the rounded corners
  (yield corner at d_y = f_y / k_e, touch corner from 0.8 d_touch + 0.2 d_y),
  f_v(d) = f_y + k_p (d - d_y).
- linear point law (F = k d per segment contact, n segments): f L = n k d.
- Hertz point law (F = k d^1.5 per segment contact): f L = n k d^1.5.

Run: python3 machines/plate-press/expected_peak_forces.py
"""
import math

L = 0.05             # m, stem length
D, T = 0.0035, 0.0005  # m, outer diameter, wall
RHO = 1500.0         # kg/m^3, wall density
MASS_SCALING = 100.0
G = 9.81
N_SEGMENTS = 10
DELTA = 0.0012       # m, largest gap reduction (amplitudes [0.4, 0.8, 1.2] mm)

# wheat-steel.yaml
K_E, F_Y, K_P, D_TOUCH = 9.0e6, 600.0, 2.0e4, 1.25e-3
D_Y = F_Y / K_E

W = RHO * math.pi / 4 * (D**2 - (D - 2 * T) ** 2) * L * MASS_SCALING * G  # N


def plastic_f(d):
    """Virgin force per length on the plateau (valid between the two rounded corners)."""
    lo = D_Y + 0.2 * min(D_Y, D_TOUCH - D_Y)
    hi = D_TOUCH - 0.2 * (D_TOUCH - D_Y)
    assert lo <= d <= hi, f"d = {d} is outside the plateau [{lo}, {hi}]"
    return F_Y + K_P * (d - D_Y)


def split(force_of_d):
    """d_top with force(d_bottom) = force(d_top) + W, d_top + d_bottom = DELTA (bisection)."""
    a, b = 0.0, DELTA / 2
    for _ in range(200):
        m = 0.5 * (a + b)
        if force_of_d(DELTA - m) - force_of_d(m) > W:
            a = m
        else:
            b = m
    return 0.5 * (a + b)


def report(name, force_of_d):
    d_top = split(force_of_d)
    print(f"{name}: F(Delta/2) = {force_of_d(DELTA / 2):.4f} N, with the weight "
          f"W = {W:.4f} N on the bottom plate: d_top = {d_top * 1e3:.4f} mm, "
          f"F_top = {force_of_d(d_top):.4f} N")


report("single-stem-plate (plastic)", lambda d: L * plastic_f(d))
report("single-stem-compare-linear", lambda d: N_SEGMENTS * 4.5e4 * d)
report("single-stem-compare-hertz", lambda d: N_SEGMENTS * 5.51e6 * d**1.5)
