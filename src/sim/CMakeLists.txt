# The time loop: building the model, the stable step, joint and body forces, integration.
add_library(stemsim_sim STATIC
  adaptive_step.cpp
  body_forces.cpp
  integrator.cpp
  joint_forces.cpp
  machine_dynamics.cpp
  model_builder.cpp
  simulation.cpp
  stable_time_step.cpp
  work_booking.cpp
)
target_link_libraries(stemsim_sim PUBLIC stemsim_model stemsim_stems stemsim_collision
  stemsim_contact_stage stemsim_feed OpenMP::OpenMP_CXX)
