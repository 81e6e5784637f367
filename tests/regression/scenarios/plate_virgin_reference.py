#!/usr/bin/env python3
"""Independent values for plate-press-shipped-law.yaml, from the law's own data only.

A straw of length L between two flat plates, monotone loading, no gravity: each contact
deforms by d = Delta / 2 and carries f_v(d) per unit length over the whole length, so the top
plate reads F(Delta) = L f_v(Delta / 2) (README "Contact laws"; physics.md §2).

f_v is the `loading.curve` of machines/plate-press/wheat-steel.yaml as VirginCurve::from_curve
defines it (src/contact/virgin_curve.hpp): the corner lines k_e d up to d_y = f_y / k_e, then
f_y + k_p (d - d_y) up to d_touch, then + k_d (d - d_touch); each corner c (slope s1 -> s2) is
replaced on [c - w, c + w] by the quadratic blend f_1(d) + (s2 - s1) (d - c + w)^2 / (4 w),
w_y = 0.2 min(d_y, d_touch - d_y), w_t = 0.2 (d_touch - d_y).

Writes plate-virgin.csv (top_plate.position = -Delta, top_plate.fz = F) and prints the peak.
Run: python3 tests/regression/scenarios/plate_virgin_reference.py
"""
import os

L = 0.05
K_E, F_Y, K_P, D_TOUCH, K_D = 9.0e6, 600.0, 2.0e4, 1.25e-3, 5.0e9
D_Y = F_Y / K_E
W_Y = 0.2 * min(D_Y, D_TOUCH - D_Y)
W_T = 0.2 * (D_TOUCH - D_Y)


def lines(d):
    if d <= D_Y:
        return K_E * d
    if d <= D_TOUCH:
        return F_Y + K_P * (d - D_Y)
    return F_Y + K_P * (D_TOUCH - D_Y) + K_D * (d - D_TOUCH)


def f_v(d):
    if D_Y - W_Y <= d <= D_Y + W_Y:
        return K_E * d + (K_P - K_E) * (d - D_Y + W_Y) ** 2 / (4 * W_Y)
    if D_TOUCH - W_T <= d <= D_TOUCH + W_T:
        base = F_Y + K_P * (d - D_Y)
        return base + (K_D - K_P) * (d - D_TOUCH + W_T) ** 2 / (4 * W_T)
    return lines(d)


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "plate-virgin.csv"), "w") as out:
        out.write("top_plate.position,top_plate.fz\n")
        # 0.01 mm steps up to Delta = 1.15 mm (the run records to 1.2 mm).
        for k in range(116):
            delta = 1.0e-5 * k
            out.write(f"{-delta:.6g},{L * f_v(delta / 2):.6g}\n")
    print(f"F(1.2 mm) = L f_v(0.6 mm) = {L * f_v(0.6e-3):.5g} N; "
          f"yield at Delta = {2 * D_Y * 1e3:.4g} mm, F = {L * f_v(D_Y):.5g} N")
