name: bulk-box
machine: bulk-box.urdf
motion:
  - joint: plate_slide
    profile: {type: ramp, velocity: -0.1}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: ../plate-press/wheat-steel.yaml}
      wheat: {params: ../plate-press/wheat-wheat.yaml}
    friction: {steel: 0.27, wheat: 0.23}
stems:
  - material: wheat
    count: 150
    length: 0.2
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 5
    placement:
      type: fill
      region: {box: [[-0.105, -0.105, 0.003], [0.105, 0.105, 0.07]]}
      orientation: planar
    initial_velocity: [0, 0, -0.3]
phases:
  - {name: settle, until: {kinetic_to_elastic: 1.0e-2, max_time: 0.15}}
  - {name: compress, duration: 0.8}
  - {name: hold, duration: 0.2, motions: hold}
bulk: {link: plate, area: 0.0484, height_at_zero: 0.15}
simulation:
  time_step: auto
  mass_scaling: 1000
  gravity: [0, 0, -9.81]
  seed: 1
output:
  every: 0.005
  vtk: false
