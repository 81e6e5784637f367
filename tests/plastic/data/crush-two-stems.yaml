# Stem 0 lies between the plates and is crushed once (gap reduction 1.2 mm, 0.6 mm per
# contact, below the crack deformation), then the top plate lifts 10 mm out of the way.
# Stem 1 waits far outside the plates (y = 0.2 m); the test lays it onto the crushed stem.
# No gravity (mass scaling would scale it); laws: the shipped wheat-steel / wheat-wheat files.
name: crush-two-stems
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: table, file: crush-then-lift.csv}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: ../../../machines/plate-press/wheat-steel.yaml}
      wheat: {params: ../../../machines/plate-press/wheat-wheat.yaml}
    friction: {steel: 0.27, wheat: 0.23}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 5
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 5
    placement: {type: line, start: [-0.025, 0.2, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.5
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, 0]
output:
  vtk: false
