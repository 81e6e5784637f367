# The load–unload–reload test of single-stem-plate.yaml with the classic *linear* contact law
# (Leblicq 2016 Eq. 1, F = k delta), for comparison with the data-based plastic law
# (scripts/plot_comparison.py draws the three runs into one plot).
#
# Same initial stiffness: the plastic law gives, per contact, a force per length f = k_e d, so
# a stem of length L lying flat between the plates pushes back with F = k_e L d, d = Delta / 2
# per contact (both plates carry the same force): dF/dDelta = k_e L / 2 = 2.25e5 N/m with
# k_e = 9.0e6 N/m^2, L = 0.05 m. A point law acts once per segment contact on that segment's
# deepest overlap, so n = 10 segments lying flat give F = n k d: the same plate stiffness needs
#   k = k_e L / n = k_e l = 9.0e6 * 0.005 = 4.5e4 N/m   (per segment contact; scale it with l
# when you change `segments`). The linear law then matches the plastic one up to the yield
# point (d_y = f_y / k_e = 67 um per contact, Delta = 0.13 mm) and keeps rising; it unloads
# along the loading line and leaves no residual gap.
name: single-stem-compare-linear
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
      steel: {model: linear, k: 4.5e4, damping: {restitution: 0.5}}
      wheat: {model: linear, k: 4.5e4, damping: {restitution: 0.5}}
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
  # expected_peak_forces.py: F_top = (n k Delta - W) / 2 = (4.5e5 N/m * 1.2 mm - 0.35 N) / 2
  # = 269.83 N (no history: the last stroke's depth alone sets it). 1 %: contact damping at
  # 5 mm/s and the straw's sag are ~0.1 % of it.
  - {metric: peak_force.top_plate, value: 269.83, rel_tol: 0.01}
  - {metric: energy.balance_error, min: 0, max: 0.01}
