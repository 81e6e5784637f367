# The project's own check of the shipped plastic law (machines/plate-press/wheat-steel.yaml,
# unchanged: k_d and segments as shipped) on the shipped plate press: one straw of length
# L = 0.05 m pressed monotonically to a gap reduction Delta = 1.2 mm. Gravity is off, so both
# plate contacts deform by Delta / 2 and the plate reads F = L f_v(Delta / 2) (virgin curve of
# the params file). Independent values: plate_virgin_reference.py next to this file.
name: plate-press-shipped-law
machine: ../../../machines/plate-press/plate-press.urdf
motion:
  - joint: top_plate_slide
    profile: {type: ramp, velocity: -0.02}      # 1.2 mm in 0.06 s
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    shear_modulus: 4.0e8
    joint_damping: 0.05
    contact:
      steel: {params: ../../../machines/plate-press/wheat-steel.yaml}
    friction: {steel: 0.27}
stems:
  - material: wheat
    count: 1
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement: {type: line, start: [-0.025, 0, 0.00175], direction: [1, 0, 0]}
simulation:
  duration: 0.06
  time_step: auto
  mass_scaling: 100
  gravity: [0, 0, 0]
  seed: 1
output:
  every: 0.0005
  vtk: false
  plots: false
expect:
  # L f_v(0.6 mm) = 30.533 N on the plateau (f_y + k_p (d - d_y)); 2 % as for the shipped
  # single-stem-plate (today's run: +0.1 %).
  - {metric: peak_force.top_plate, value: 30.533, rel_tol: 0.02}
  # The whole virgin curve F(Delta) = L f_v(Delta / 2), with the rounded yield corner
  # (plate-virgin.csv). Errors relative to the peak: on the plateau the run is within 0.2 %;
  # in the elastic start (Delta < 0.13 mm) the plate closing at 20 mm/s also meets contact
  # damping and the straw's inertia (today up to 2.4 % of the peak there). RMS 1.5 % and max
  # 4 % leave room for those and fail a plateau or an elastic stiffness 5 % off the data.
  - {curve: top_plate.fz, x: top_plate.position, reference: plate-virgin.csv, rms_tol: 0.015, max_tol: 0.04}
  - {metric: energy.balance_error, min: 0, max: 0.01}
