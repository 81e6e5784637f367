# A clamped straw with a tip load (machines/beams/cantilever.yaml, 10 segments): the tip
# deflection is F L^3 / (3 E I) = 0.01 * 0.05^3 / (3 * 5e9 * 5.4487e-12) = 1.5294e-5 m
# (Euler-Bernoulli; shear deflection of this slender tube is < 0.1 %), relaxed to its static
# shape by global damping 2 omega_1 over a few settling times.
name: cantilever-tip
materials:
  wheat: {wall_density: 1500, youngs_modulus: 5.0e9, shear_modulus: 4.0e8}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [0, 0, 0], direction: [1, 0, 0]}
    supports: [{at: start, type: clamped}]
    loads: [{at: end, force: [0, 0, -0.01]}]
simulation: {duration: 0.01, time_step: auto, global_damping: 5522, seed: 1}
output:
  every: 0.0005
  vtk: false
  probes: [{name: tip, stem: 0, at: 1.0}]
expect:
  # 2 %: the discrete chain of 10 joints and the residual motion after 0.01 s (today +0.6 %).
  - {metric: probes.tip.dz, value: -1.5294e-5, rel_tol: 0.02}
  - {metric: energy.balance_error, min: 0, max: 0.01}
