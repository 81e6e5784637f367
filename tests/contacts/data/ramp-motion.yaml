# The plate press's top plate on a ramp (opening, +2 mm/s); the stem lies far outside the
# plates, so nothing but the motion profile moves the link (motion-profile test).
name: ramp-motion
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: 0.002}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact:
      steel: {model: linear, k: 1.0e5}
stems:
  - material: wheat
    length: 0.02
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 2
    placement: {type: line, start: [0.3, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.1
  mass_scaling: 1000
  gravity: [0, 0, 0]
output:
  every: 0.001
  vtk: false
  plots: false
