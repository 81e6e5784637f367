# 300 identical straws whose wheat-wheat law has parameters given as distributions (as
# `stemsim fit --distributions` writes them): every stem draws its own k_e, f_y and lambda_p.
name: sampled-law
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      wheat:
        model: plastic
        loading: {curve: {k_e: {dist: normal, mean: 9.0e6, sd: 9.0e5}, f_y: {dist: lognormal, mean: 600, sd: 120}, k_p: 2.0e4, d_touch: 1.25e-3, k_d: 5.0e9}}
        plasticity: {elastic_limit: 6.0e-5, lambda_p: {dist: uniform, min: 0.5, max: 0.7}, unload_exponent: 2.0}
        damping: {restitution: 0.5}
    friction: {wheat: 0.23}
stems:
  - material: wheat
    count: 300
    length: 0.01
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 2
    placement: {type: fill, region: {box: [[0, 0, 0], [0.3, 0.3, 0.3]]}, orientation: random}
simulation:
  duration: 0.001
  time_step: auto
  gravity: [0, 0, 0]
  seed: 5
output:
  vtk: false
