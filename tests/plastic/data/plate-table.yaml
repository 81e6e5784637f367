# Plate press, one straw, load–unload–reload cycles with the plastic law in *table* form
# (per contact force per length vs deformation, physics.md §2). Quasi-static: no gravity
# (mass scaling would scale it too), mass scaling 100, 5 segments.
name: plate-table
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: cycles, velocity: -0.005, amplitudes: [0.0004, 0.0008, 0.0012]}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel:
        model: plastic
        loading:
          table:
            deformation: [0, 2.5e-5, 5.0e-5, 8.0e-5, 1.2e-4, 2.0e-4, 3.5e-4, 5.0e-4, 7.0e-4, 1.0e-3]
            force_per_length: [0, 225, 430, 540, 590, 620, 650, 680, 720, 800]
        plasticity: {elastic_limit: 5.0e-5, lambda_p: 0.5, unload_exponent: 2.5}
        damage: {crack_deformation: 9.0e-4, bending_factor: 0.2}
        damping: {restitution: 0.5}
    friction: {steel: 0.27}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 5
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.96
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, 0]
  seed: 1
output:
  every: 0.002
  vtk: false
