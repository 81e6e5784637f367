# One wheat straw pressed between the plates of the plate press, loaded, unloaded and reloaded
# to growing gap reductions (physics.md §2). The plate force vs gap reduction shows the plastic
# law with damage: the residual gap after each unloading is 2 d_p.
name: single-stem-plate
machine: plate-press.urdf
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
      steel: {params: wheat-steel.yaml}
      wheat: {params: wheat-wheat.yaml}
    friction: {steel: 0.27, wheat: 0.23}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.96
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  seed: 1
output:
  every: 0.002
  vtk: true
