# The simulated model and its state (header-only data): segments, joints, stems, machine links,
# the per-step state vectors. Every stage reads these; they depend on nothing but the scenario.
add_library(stemsim_model INTERFACE)
target_link_libraries(stemsim_model INTERFACE stemsim_core stemsim_scenario stemsim_geometry
  stemsim_machine)
