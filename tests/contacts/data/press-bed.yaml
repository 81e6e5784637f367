# Two crossed layers of 28 wheat straws (2240 segments) between the plates of
# two-layer-press.urdf, pressed by the top plate: enough segments and contacts that every
# parallel loop of the step runs on several threads (thread-determinism test).
name: press-bed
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
    count: 28
    length: 0.09
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 40
    placement: {type: line, start: [-0.045, -0.04725, 0.00175], direction: [1, 0, 0],
                spacing: 0.0035, offset_direction: [0, 1, 0]}
  - material: wheat                     # upper layer, along y
    count: 28
    length: 0.09
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 40
    placement: {type: line, start: [-0.04725, -0.045, 0.00525], direction: [0, 1, 0],
                spacing: 0.0035, offset_direction: [1, 0, 0]}
simulation:
  duration: 0.0004
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, -9.81]
output:
  every: 0.0001
  vtk: false
