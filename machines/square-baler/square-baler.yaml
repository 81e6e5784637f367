# Square baler at 1/4 scale (machines/README.md, README "Square baler"): chamber 0.09 x 0.115 m
# (a small square baler's 0.36 x 0.46 m / 4), plunger stroke 0.175 m (0.7 m / 4) on a
# slider-crank at the real 93 strokes/min, a charge of 30 wheat straws (80 mm, 1/4 of a 0.32 m
# straw; D 3.5 mm, t 0.5 mm, 4 segments) fed every stroke while the plunger is retracted, and
# the tension rail pressed down by a cylinder at a set force: the bale's density follows from
# that force through the friction it makes the bale hold. Four strokes.
# Mass scaling 1e4 (the time step it allows, 2e-5 s) with gravity 0.0981 m/s^2 (the stems
# weigh 100 times their true weight): a demonstration of a baler's cycle within a laptop's
# minutes, dynamic, not quasi-static (the quasi-static watch warns).
name: square-baler
machine: square-baler.urdf
motion:
  - joint: plunger_crank
    # Starts retracted (phase pi): the first charge arrives at t = 0.
    profile: {type: crank, radius: 0.0875, rod: 0.3, rpm: 93, phase: 3.141592653589793}
  # The density control: a cylinder presses the tension rail down at a set force (N, along
  # the joint's +z axis: negative presses down); the rail moves with its URDF inertial (2 kg).
  - joint: rail_cylinder
    profile: {type: force, force: -400}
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
  # No stems at the start: the group gives the charges their properties.
  - material: wheat
    count: 0
    length: 0.08
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
feed:
  joint: plunger_crank
  stems: {group: 0, count: 30}
  # In front of the retracted plunger, under the roof, between the walls.
  region: {box: [[0.004, -0.044, 0.002], [0.17, 0.044, 0.113]]}
  orientation: planar
  velocity: [0, 0, 0]
bulk: {link: plunger, area: 0.01035, height_at_zero: 0.575}
simulation:
  duration: 2.58
  time_step: auto
  mass_scaling: 1.0e3
  gravity: [0, 0, -0.981]
  history_stations: 16
  seed: 1
output:
  every: 0.005
  plots: true
  vtk: false
