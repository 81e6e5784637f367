# Wheat straw (D 3.5 mm, t 0.5 mm) against another wheat straw: data-based plastic law per contact
# (physics.md §2; interface.md contact block). Force per unit contact length vs radial
# deformation of the cross-section at one contact.
model: plastic
loading:
  curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}
plasticity: {elastic_limit: 6.0e-5, lambda_p: 0.6, unload_exponent: 2.0}
damage: {crack_deformation: 8.0e-4, bending_factor: 0.1}
damping: {restitution: 0.5}
