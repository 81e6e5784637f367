# Square baler at 1/4 scale (machines/README.md, README "Square baler"): chamber 0.09 x 0.115 m
# (a small square baler's 0.36 x 0.46 m / 4), plunger stroke 0.175 m (0.7 m / 4) on a
# slider-crank at the real 93 strokes/min, a charge of 30 wheat straws (80 mm, 1/4 of a 0.32 m
# straw; D 3.5 mm, t 0.5 mm, 4 segments: 17 g, a full-scale charge's mass / 64) fed every stroke
# while the plunger is retracted, and the hinged tension rail pressed down by a cylinder at a
# set force. Four strokes (2.58 s).
# True gravity and mass scaling 100: the stems fall, slide and decelerate as real straw does
# (weight and inertia scaled alike; friction stops a stem at mu g = 2.6 m/s^2), so the charges
# stay in the chamber. (At mass scaling 1e3 with gravity 0.981 they glided out of it.) The
# adaptive step follows the joint springs (7.5e-6 to 9.1e-6 s; a fixed step would be 2.2e-6 s,
# set by the densification slope the plunger never reaches here).
#
# Measured (2026-12-17, session 10, Release, 1 thread): see README "Square baler". The bale
# density at the front dead centres rises from the second stroke on (the first two charges
# spread into the empty chamber); the stems form a mat a few straws thick on the floor, so the
# tension rail does not touch the bale in these four strokes and its force changes nothing
# here (a running baler's chamber is full of the previous bale; that bed is ~2000 segments
# more than this laptop scenario).
name: square-baler
machine: square-baler.urdf
motion:
  - joint: plunger_crank
    # Starts retracted (phase pi): the first charge arrives at t = 0.
    profile: {type: crank, radius: 0.0875, rod: 0.3, rpm: 93, phase: 3.141592653589793}
  # The density control: a cylinder presses the hinged tension rail's far end down with 800 N
  # at 0.2 m from the hinge: a torque of 160 N m about the hinge's +y axis (positive turns the
  # rail's end down); the rail turns with its URDF inertial (2 kg on the bar).
  - joint: rail_cylinder
    profile: {type: force, force: 160}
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
  time_step: adaptive
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  history_stations: 16
  seed: 1
output:
  every: 0.005
  plots: true
  vtk: false
