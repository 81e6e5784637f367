add_library(stemsim_app STATIC commands.cpp output_records.cpp progress.cpp run_scenario.cpp)
target_link_libraries(stemsim_app PUBLIC stemsim_sim stemsim_output stemsim_scenario CLI11::CLI11 yaml-cpp)

add_executable(stemsim main.cpp)
target_link_libraries(stemsim PRIVATE stemsim_app)
