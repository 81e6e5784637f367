# A straw lying along the x axis on the plate press's bottom plate; gravity tilted about y by
# the angle `incline` (set by the test through simulation.gravity) is the same as a plate
# tilted by that angle with the straw along its slope. The top plate moves away at once.
# Friction wheat-steel mu = 0.27 (friction angle 15.1 deg), spring friction (the default).
# This file: the same with the Werner-Haff law (automatic gamma_t).
name: incline-werner-haff
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: 0.04}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: ../../../machines/plate-press/wheat-steel.yaml}
    friction: {steel: {mu: 0.27, model: werner_haff}}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 1.0
  time_step: auto
  mass_scaling: 1
  gravity: [0, 0, -9.81]
output:
  vtk: false
