add_library(stemsim_app STATIC commands.cpp output_records.cpp progress.cpp run_scenario.cpp
  energy_release_check.cpp
  fit_command.cpp
  fit_validation.cpp)
target_link_libraries(stemsim_app PUBLIC stemsim_sim stemsim_output stemsim_scenario CLI11::CLI11 yaml-cpp
  stemsim_fit)

add_executable(stemsim main.cpp)
target_link_libraries(stemsim PRIVATE stemsim_app)
