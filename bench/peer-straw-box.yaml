# A peer's straw compression, ported (issue 13 item 3; bench/README.md "Peer case"): LIGGGHTS
# with flexible bonded-sphere fibres, its uniaxial compression example. 1973 straws of 56.6 mm
# axis (59.4 mm tip to tip), D 2.83 mm, in a box of 0.04 m^2 (the bench box, 0.2 x 0.2 m; the
# peer's drum has 0.0398 m^2), pressed by a plunger at 0.1 m/s for 35 mm (0.35 s). The peer
# runs 21 spheres per straw with softened moduli (14 MPa) for a time step of 2.46e-5 s: 222 s on
# one core, 14,212 steps. Here: real wheat moduli and the plate-press plastic laws, 10 segments
# per straw (19,730), mass scaling 740, the adaptive step. The straws are placed by the random
# `fill` up to the plunger's face (9.5 % solid) and weigh their true weight (gravity / mass
# scaling), so the plunger, not a settle, makes the bed: it compacts the loose fill from the top.
name: peer-straw-box
machine: ../machines/bench-box/bench-box.urdf
motion:
  - joint: plate_slide
    profile: {type: ramp, velocity: -0.1, start_time: 0.0}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: ../machines/plate-press/wheat-steel.yaml}
      wheat: {params: ../machines/plate-press/wheat-wheat.yaml}
    friction: {steel: 0.27, wheat: 0.23}
stems:
  - material: wheat
    count: 1973
    length: 0.0566
    outer_diameter: 0.00283
    wall_thickness: 0.0005
    segments: 10
    placement:
      type: fill
      region: {box: [[-0.0985, -0.0985, 0.0015], [0.0985, 0.0985, 0.1985]]}
      orientation: random
bulk: {link: plate, area: 0.04, height_at_zero: 0.2}
simulation:
  duration: 0.35
  time_step: adaptive
  mass_scaling: 740
  gravity: [0, 0, -0.013257]   # 9.81 / 740: the straws' true weight
  seed: 1
output:
  every: 0.005
  vtk: false
  plots: true
