# Two identical wheat straws, no machine, for stem–stem contact checks built in code (the tests
# move stem 1 onto stem 0 at a chosen angle and overlap and read the forces at t = 0).
# Stem–stem law: the shipped wheat-wheat.yaml (physics.md §2).
name: two-stems
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    contact:
      wheat: {params: ../../../machines/plate-press/wheat-wheat.yaml}
    friction: {wheat: 0.23}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0], direction: [1, 0, 0]}
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0.02], direction: [1, 0, 0]}
simulation:
  duration: 0.001
  time_step: auto
  gravity: [0, 0, 0]
output:
  vtk: false
