# Three-point bending of a wheat straw on the shipped rig (machines/README.md): the straw lies
# along x on the two supports (span L = 0.08 m), the nose pushes its middle down at a slow
# ramp. The beam stiffness is 48 E I / L^3 (physics.md §1), I = pi/4 (R^4 - Ri^4):
# D 3.5 mm, t 0.5 mm, E 5 GPa -> EI = 0.027243 N m^2 -> 2554.1 N/m.
# Quasi-static: mass scaling 1000 and global damping; the drag of the ramp adds a constant
# force (~0.02 N) that does not change the slope. The linear contact law is stiff enough that
# the contact compliance (nose + half of it at each support: 1.5 / k) lowers the measured
# slope by only 0.2 %. Gravity is off: the weight would be multiplied by the mass scaling.
name: three-point-bend
machine: three-point-bend.urdf
motion:
  - joint: nose_slide
    profile: {type: ramp, velocity: -0.001}     # 1 mm/s down
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {model: linear, k: 2.0e6, damping: {restitution: 0.5}}   # N/m, seed Eq. (1)
    # A straw on three convex edges is in unstable equilibrium along x (each contact normal
    # tilts away as the straw shifts); friction holds it, as in a real rig. Werner-Haff
    # (viscous-limited, no static part): it centres the straw without the static restraint of
    # the straw's ends sliding inwards on the supports, whose friction moment (mu N R, ~1.3 % of
    # F L / 4 here) beam theory's free rollers leave out.
    friction: {steel: {mu: 0.3, model: werner_haff}}
stems:
  # 21 segments of 5 mm: the nose (x = 0) and the supports (x = -+0.04) are at segment centres.
  - material: wheat
    count: 1
    length: 0.105
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 21
    placement: {type: line, start: [-0.0525, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 1.5               # s: 1.5 mm of nose travel
  time_step: adaptive          # README "Time step": the fixed step's results in fewer steps
  mass_scaling: 1000
  global_damping: 50          # 1/s
  gravity: [0, 0, 0]
  seed: 1
output:
  every: 0.01
  vtk: true
expect:
  # 48 E I / L^3 * 1.5 mm = 2554.1 N/m * 0.0015 m = 3.831 N (plus ~0.5 % drag).
  - {metric: peak_force.nose, value: 3.831, rel_tol: 0.05}
  # The whole force-deflection line against beam theory (beam-theory.csv, written by
  # beam_reference.py from 48 E I / L^3 alone). Errors relative to the peak 3.83 N: the ramp's
  # drag (~0.015-0.02 N, 0.5 %) and the contact compliance (0.2 % of the slope) stay under
  # 1 % everywhere; 1 % RMS / 2 % max leaves room for them and fails a wrong stiffness.
  - {curve: nose.fz, x: nose.position, reference: beam-theory.csv, rms_tol: 0.01, max_tol: 0.02}
