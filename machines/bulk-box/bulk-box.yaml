name: bulk-box
machine: bulk-box.urdf
motion:
  - joint: plate_slide
    profile: {type: table, file: stroke.csv}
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
    count: 60
    length: 0.1
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement:
      type: fill
      region: {box: [[-0.09, -0.09, 0.003], [0.09, 0.09, 0.03]]}
      orientation: planar
    initial_velocity: [0, 0, -0.2]
phases:
  - {name: pour, duration: 0.08, motions: hold}
  - {name: settle, until: {kinetic_to_elastic: 1.0e-2, max_time: 0.04}, global_damping: 10}
  - {name: compress, duration: 0.15}
  - {name: hold, duration: 0.02, motions: hold}
bulk: {link: plate, area: 0.0484, height_at_zero: 0.045}
simulation:
  time_step: auto
  mass_scaling: 1.0e4
  history_stations: 8
  gravity: [0, 0, -0.0981]
  seed: 1
output:
  every: 0.002
  plots: true
  vtk: false
