# One wheat straw pressed between the plates of the plate press, loaded, unloaded and reloaded
# to growing gap reductions (physics.md §2). The plate force vs gap reduction shows the plastic
# law with damage: the residual gap after each unloading is 2 d_p.
name: single-stem-plate
machine: plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: cycles, velocity: -0.005, amplitudes: [0.0004, 0.0008, 0.0012]}
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: wheat-steel.yaml}
      wheat: {params: wheat-wheat.yaml}
    friction: {steel: 0.27, wheat: 0.23}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.96
  time_step: adaptive          # README "Time step": the fixed step's results in fewer steps
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  seed: 1
output:
  every: 0.002
  vtk: true
expect:
  # Independent values: expected_peak_forces.py (next to this file) from the contact law's own
  # data and statics. The last stroke closes the gap by Delta = 1.2 mm, deeper than the earlier
  # cycles, so both plate contacts are on the virgin curve (monotone loading of a flat
  # contact): F = L f_v(d_top), d_top + d_bottom = Delta, the straw's weight (x100 mass scaling,
  # 0.35 N) on the bottom plate. On the plateau f_v = f_y + k_p (d - d_y):
  # 30.36 N (30.53 N = L f_v(Delta / 2) without the weight). 2 %: the plateau is flat (1 mm of
  # d_top is 20 N/m of f), so 2 % covers how the weight splits the gap, the rounded yield corner
  # and damping at 5 mm/s; a law off its data by more than that fails.
  - {metric: peak_force.top_plate, value: 30.36, rel_tol: 0.02}
  # Conservation of energy: work in = stored + dissipated (ledger, physics.md §5).
  - {metric: energy.balance_error, min: 0, max: 0.01}
