# A cantilever straw (clamped at x = 0, tip load 0.01 N down) and a short crusher straw parked
# far away (y = 0.5 m). The test presses the crusher onto the cantilever at x = 0.01 m (the
# joint between segments 1 and 2) past the crack deformation, then runs the cantilever
# through that damaged joint. The stem–stem law has its own damaged curve set (physics.md §2).
# Global damping 1.2 omega_1 of the intact cantilever (omega_1 = 1.8751^2 sqrt(EI / (rho A L^4))
# = 2.76e3 rad/s): the intact mode at damping ratio 0.6, the softer damaged one near critical;
# both settle to well below 1e-3 of their deflection within the 6 ms run.
name: cantilever-damage
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      wheat:
        model: plastic
        loading: {curve: {k_e: 9.0e6, f_y: 600, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e7}}
        plasticity: {elastic_limit: 6.0e-5, lambda_p: 0.6, unload_exponent: 2.0}
        damage:
          crack_deformation: 8.0e-4
          bending_factor: 0.1
          damaged:
            loading: {curve: {k_e: 3.0e6, f_y: 200, k_p: 1.0e4, d_touch: 1.25e-3, k_d: 5.0e7}}
            plasticity: {elastic_limit: 2.0e-5, lambda_p: 0.8, unload_exponent: 3.0}
        damping: {restitution: 0.5}
    friction: {wheat: 0.23}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [0, 0, 0], direction: [1, 0, 0]}
    supports:
      - {at: start, type: clamped}
    loads:
      - {at: end, force: [0, 0, -0.01]}
  - material: wheat
    count: 1
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement: {type: line, start: [0.01, 0.5, 0], direction: [0, 1, 0]}
simulation:
  duration: 0.006
  time_step: auto
  gravity: [0, 0, 0]
  global_damping: 3300
output:
  vtk: false
