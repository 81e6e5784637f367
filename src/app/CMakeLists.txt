add_library(stemsim_app STATIC commands.cpp output_records.cpp progress.cpp thread_choice.cpp
  run_scenario.cpp run_summary.cpp run_driver.cpp stop_signal.cpp phased_run.cpp
  energy_release_check.cpp
  fit_command.cpp
  fit_validation.cpp
  csv_table.cpp golden_curve.cpp expectation_check.cpp child_runs.cpp scenario_files.cpp
  yaml_inplace_edit.cpp regress_command.cpp regress_table.cpp regress_junit.cpp regress_update.cpp
  regress_report.cpp sweep_grid.cpp sweep_table.cpp sweep_report.cpp sweep_command.cpp)
target_link_libraries(stemsim_app PUBLIC stemsim_sim stemsim_checkpoint stemsim_phases stemsim_bulk stemsim_output stemsim_scenario CLI11::CLI11 yaml-cpp
  stemsim_fit stemsim_report stemsim_feed)

add_executable(stemsim main.cpp)
target_link_libraries(stemsim PRIVATE stemsim_app)
