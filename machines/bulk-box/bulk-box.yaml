# Bulk compression in the bulk box (machines/README.md, README "Phases, bulk compression and
# quasi-static control"): 60 wheat straws (0.1 m, 4 segments) laid flat by a planar fill and
# poured at 0.2 m/s onto the floor, settled (energy criterion, at most 0.04 s, with extra
# damping), pressed by the plate along stroke.csv (15 mm at 0.25 m/s down to the bed, then 10 mm
# at 0.05 m/s) and held 0.02 s for relaxation. Mass scaling 1e4 (adaptive steps of 38-104 us) with gravity
# 0.0981 m/s^2: the stems weigh 100 times their true weight (gravity acts on the scaled mass),
# the bed's weight is 0.86 kPa on the floor. A demonstration of the pipeline within a CI
# budget, not a quasi-static test: at this mass scaling the settle does not reach its criterion
# and the compression exceeds the quasi-static bound (both warn). No stem leaves the chamber
# (stems_outside 0: stem ends bear on steel with the end-contact law, README "Contact laws").
name: bulk-box
machine: bulk-box.urdf
motion:
  - joint: plate_slide
    profile: {type: table, file: stroke.csv}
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
    count: 60
    length: 0.1
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 4
    placement:
      type: fill
      region: {box: [[-0.09, -0.09, 0.003], [0.09, 0.09, 0.03]]}
      orientation: planar
    initial_velocity: [0, 0, -0.2]
phases:
  - {name: pour, duration: 0.08, motions: hold}
  - {name: settle, until: {kinetic_to_elastic: 1.0e-2, max_time: 0.04}, global_damping: 10}
  - {name: compress, duration: 0.26}
  - {name: hold, duration: 0.02, motions: hold}
bulk: {link: plate, area: 0.0484, height_at_zero: 0.035}
simulation:
  # Adaptive steps at half the usual safety factor: the bed's plastic work converges at first
  # order in the step (auto, 2.2e-5 s: 1.7888 J; 6.5e-5 s: 1.7967 J; adaptive at 0.15, mean
  # 8.2e-5 s: 1.7957 J, 0.39 % above auto in 4,870 steps instead of 18,364; at 0.3, mean
  # 1.65e-4 s: 1.8010 J, 0.68 %). The peak plate force is a dynamic spike that no step
  # converges (README "Time step").
  time_step: adaptive
  safety_factor: 0.15
  mass_scaling: 1.0e4
  # 32 nodes on the 25 mm segments (0.78 mm apart): every point of a 2-3 mm crossing chord reads
  # a history close to its own (8 nodes, 3.1 mm apart, give 5.5 % less plastic work: 1.690
  # against 1.789 J; the energy balance closes either way, 4.6e-4 and 1.4e-4).
  history_stations: 32
  gravity: [0, 0, -0.0981]
  seed: 1
output:
  every: 0.002
  plots: true
  vtk: false
expect:
  # Mass conservation (expected_bulk.py, from count, tube section, length and wall density):
  # stems are never removed, whatever leaves the chamber.
  - {metric: bulk.mass_total, value: 0.0424115008, rel_tol: 1.0e-9}
  # Conservation of energy: work in = stored + dissipated (ledger, physics.md §5).
  - {metric: energy.balance_error, min: 0, max: 0.01}
