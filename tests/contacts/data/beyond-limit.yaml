# Bad-motion test: the ramp (line 6) drives the top plate 5 mm down by the end of the run,
# past the lower limit of top_plate_slide (-3.5 mm in plate-press.urdf).
name: beyond-limit
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: -0.005}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact:
      steel: {model: linear, k: 1.0e5}
stems:
  - material: wheat
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 5
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 1.0
output:
  vtk: false
