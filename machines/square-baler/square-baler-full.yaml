# Square baler at full scale (machines/README.md, README "Square baler"), for bigger machines
# than a laptop: the dimensions of a small square baler, chamber 0.36 x 0.46 m, plunger stroke
# 0.7 m on a slider-crank at 93 strokes/min, a charge of 700 wheat straws of 0.32 m (D 3.5 mm,
# t 0.5 mm, 4 segments: 1.6 kg of straw) every stroke, the tension rail pressed down by a
# cylinder. Ten strokes: up to 7000 stems, 28,000 segments. Not run by CI (no expect:).
name: square-baler-full
machine: square-baler-full.urdf
motion:
  - joint: plunger_crank
    profile: {type: crank, radius: 0.35, rod: 1.2, rpm: 93, phase: 3.141592653589793}
  # The hinged tension rail pressed at its far end (0.8 m) by a cylinder of 12.8 kN: 10.24 kN m.
  - joint: rail_cylinder
    profile: {type: force, force: 10240}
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
  - material: wheat
    count: 0
    length: 0.32
    outer_diameter: {dist: normal, mean: 0.0035, sd: 0.0003}
    wall_thickness: 0.0005
    segments: 4
feed:
  joint: plunger_crank
  stems: {group: 0, count: 700}
  region: {box: [[0.016, -0.176, 0.008], [0.68, 0.176, 0.452]]}
  orientation: planar
bulk: {link: plunger, area: 0.1656, height_at_zero: 2.3}
simulation:
  duration: 6.45
  # As the 1/4-scale scenario: true gravity and mass scaling 100 keep the charges in the
  # chamber; the adaptive step follows the stiffness in use.
  time_step: adaptive
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  history_stations: 16
  seed: 1
output:
  every: 0.01
  plots: true
  vtk: true
