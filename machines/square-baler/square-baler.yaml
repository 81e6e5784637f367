# Square baler at 1/4 scale (machines/README.md, README "Square baler"): chamber 0.09 x 0.115 m
# (a small square baler's 0.36 x 0.46 m / 4), plunger stroke 0.175 m (0.7 m / 4) on a
# slider-crank at the real 93 strokes/min, a charge of 30 wheat straws (80 mm, 1/4 of a 0.32 m
# straw; D 3.5 mm, t 0.5 mm, 4 segments) fed every stroke while the plunger is retracted, and
# the hinged tension rail pressed down by a cylinder at a set force. Four strokes (2.58 s).
# Mass scaling 1e3 (time step 6.9e-6 s, set by the contact law's stiffest slope at that mass)
# with gravity 0.981 m/s^2 (the stems weigh 100 times their true weight).
#
# Measured (2026-12-17, session 9, Release): 375,601 steps; 162 s wall on 1 thread (the
# automatic choice below 2048 segments; the first stroke, 30 stems: 25.5 s on 1 thread, 19.8 s
# on 2, paired runs). Energy balance error 0.023; peak plunger force 0.9 / 1.3 / 1.1 / 0.7 kN
# in strokes 1-4 (at 92-97 deg of crank), 29-38 % of the stem length damaged.
# IT IS NOT YET A BALER, and its numbers are not results: the plunger meets stems 1000 times
# heavier than straw at up to 0.85 m/s and launches them; friction decelerates them at only
# mu g = 0.26 m/s^2, so they glide out of the open chamber (88 of 120 stems by stroke 4,
# `ejected` per stroke), the rail rests on its stop whatever its cylinder's force, and the bale
# density does not rise stroke after stroke (7.8, 4.7, 4.9, 4.4 kg/m^3). With true gravity
# (friction 2.6 m/s^2, the stems' weight x 1000) a run takes over 10 minutes. A baler whose
# charges stay in the chamber needs mass scaling <= ~10 at this speed (10 times the steps).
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
  time_step: auto
  mass_scaling: 1.0e3
  gravity: [0, 0, -0.981]
  history_stations: 16
  seed: 1
output:
  every: 0.005
  plots: true
  vtk: false
