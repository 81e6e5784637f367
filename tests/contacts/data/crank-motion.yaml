# The plate press's top plate driven by a slider-crank (r 1 mm, rod 3 mm, 600 rpm: one turn
# in 0.1 s, physics.md §4); the stem lies far outside the plates, so nothing but the motion
# profile moves the link (motion-profile test).
name: crank-motion
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: crank, radius: 0.001, rod: 0.003, rpm: 600}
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
