# The load–unload–reload test of single-stem-plate.yaml with the classic *Hertz* contact law
# (Leblicq 2016 Eq. 2, F = k delta^1.5), for comparison with the data-based plastic law
# (scripts/plot_comparison.py draws the three runs into one plot).
#
# "Same initial stiffness" cannot hold literally: Hertz starts with zero tangent stiffness.
# We match the plastic law over its elastic range instead: the same plate force at the yield
# point d_y = f_y / k_e = 6.67e-5 m per contact (Delta = 0.13 mm), where the plastic law gives
# F = f_y L = 600 * 0.05 = 30 N (the same secant stiffness F / Delta there). A point law acts
# once per segment contact on its deepest overlap, so n = 10 segments lying flat give
# F = n k d^1.5, hence
#   k = f_y L / (n d_y^1.5) = f_y l / d_y^1.5 = 600 * 0.005 / (6.667e-5)^1.5 = 5.51e6 N/m^1.5
# (per segment contact; scale it with l when you change `segments`). Hertz then keeps
# stiffening where the straw yields, and unloads along its loading curve: no residual gap.
name: single-stem-compare-hertz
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
      steel: {model: hertz, k: 5.51e6, damping: {restitution: 0.5}}
      wheat: {model: hertz, k: 5.51e6, damping: {restitution: 0.5}}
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
  # Adaptive (README "Time step"): peak 808.6 N against auto's 810.0 N, energy balance 6.1e-5
  # (auto 3.4e-5). Until the machine's work was booked from the links' own displacement
  # (2026-12-18) this point law's balance depended on where the stroke reversals fell within a
  # step (fixed 2.0 / 5.0 / 6.9 us: 1.8e-3 / 1.1e-2 / 2.0e-2; now 1.7e-5 / 4.3e-5 / 5.9e-5).
  time_step: adaptive
  mass_scaling: 100
  gravity: [0, 0, -9.81]
  seed: 1
output:
  every: 0.002
  vtk: true
expect:
  # expected_peak_forces.py: n k d_top^1.5 with d_top + d_bottom = 1.2 mm and the weight on the
  # bottom plate: 809.63 N (809.80 N at d = Delta / 2). 1 % as for the linear law.
  - {metric: peak_force.top_plate, value: 809.63, rel_tol: 0.01}
  - {metric: energy.balance_error, min: 0, max: 0.01}
