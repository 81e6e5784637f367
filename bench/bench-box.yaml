# Benchmark bed (bench/README.md): 2000 wheat stems of 10 segments (20,000 segments), random
# orientations, filled into the bench box, settled under gravity and pressed by the top plate.
# Mass scaling 1e4 (time step 2.2e-5 s; 1e6 until session 8, whose 35 kg segments went through
# the floor), a fast plate and a short settle: the bed is a
# workload, not an experiment (bench/README.md); they change no cost per step.
name: bench-box
machine: ../machines/bench-box/bench-box.urdf
motion:
  - joint: plate_slide
    profile: {type: ramp, velocity: -1.5, start_time: 0.0}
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
    count: 2000
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
    segments: 10
    placement:
      type: fill
      region: {box: [[-0.1, -0.1, 0.0], [0.1, 0.1, 0.2]]}
      orientation: random
    initial_velocity: [0, 0, -1.0]
simulation:
  duration: 0.1               # s: the benchmark runs ~0.06 s; the plate's travel (URDF limit -0.2 m) allows 0.13 s
  time_step: auto
  mass_scaling: 1.0e4
  gravity: [0, 0, -9.81]
  global_damping: 5
  seed: 7
output:
  vtk: false
  plots: false
