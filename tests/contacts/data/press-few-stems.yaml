# Five wheat straws in two crossed layers between the plates of two-layer-press.urdf, pressed
# by the top plate while the bottom plate holds: plate, stem-stem and friction contacts, no
# gravity and no point loads, so the joint forces sum to zero and the stems' total force is
# the contact force alone (Newton's third law test).
name: press-few-stems
machine: two-layer-press.urdf
motion:
  - joint: bottom_plate_slide
    profile: {type: hold}
  - joint: top_plate_slide
    profile: {type: ramp, velocity: -0.05}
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
  - material: wheat                     # lower layer, along x, neighbours just touching
    count: 3
    length: 0.06
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.03, -0.0035, 0.00175], direction: [1, 0, 0],
                spacing: 0.0035, offset_direction: [0, 1, 0]}
  - material: wheat                     # upper layer, along y, across the lower one
    count: 2
    length: 0.06
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.011, -0.03, 0.00525], direction: [0, 1, 0],
                spacing: 0.02, offset_direction: [1, 0, 0]}
simulation:
  duration: 0.004
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, 0]
output:
  every: 0.0005
  vtk: false
