add_library(stemsim_scenario STATIC
  distribution.cpp
  distribution_math.cpp
  motion_table.cpp
  overrides.cpp
  read_contact.cpp
  read_distribution.cpp
  read_material.cpp
  read_motion.cpp
  read_phases.cpp
  read_run.cpp
  read_stems.cpp read_feed.cpp
  scenario_reader.cpp
  yaml_document.cpp
  yaml_value.cpp)
target_link_libraries(stemsim_scenario PUBLIC stemsim_core yaml-cpp)
