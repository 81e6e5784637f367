# A wheat straw clamped at one end with a 10 mN tip load (physics.md §1 check): the tip
# deflection must be F L^3 / (3 E I) = 0.01 * 0.05^3 / (3 * 5e9 * 5.4487e-12) = 1.5294e-5 m.
# Global damping 2 * omega_1 (omega_1 = 1.8751^2 sqrt(EI / (rho A L^4)) = 2761 rad/s) relaxes
# the beam to its static shape.
name: cantilever
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [0, 0, 0], direction: [1, 0, 0]}
    supports:
      - {at: start, type: clamped}
    loads:
      - {at: end, force: [0, 0, -0.01]}
simulation:
  duration: 0.01
  time_step: adaptive          # README "Time step": the fixed step's results in fewer steps
  global_damping: 5522
  seed: 1
output:
  every: 0.0005
  vtk: true
  probes:
    - {name: tip, stem: 0, at: 1.0}
expect:
  - {metric: probes.tip.dz, value: -1.5294e-5, rel_tol: 0.02}
