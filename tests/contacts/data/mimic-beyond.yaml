# mimic-press.urdf: the top plate on a ramp (opening, +2 mm/s); its two mimics move with it.
# The stem lies between the plates, touching none of them (mimic-joint test).
name: mimic-beyond
machine: mimic-press.urdf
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
    placement: {type: line, start: [0.12, 0, 0.05], direction: [1, 0, 0]}
simulation:
  duration: 20.0
  mass_scaling: 1000
  gravity: [0, 0, 0]
output:
  every: 0.1
  vtk: false
  plots: false
