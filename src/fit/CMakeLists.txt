# `stemsim fit`: fitting the plastic contact law to a measured compression test (interface.md
# "Measurement CSV for stemsim fit"; physics.md §2).
add_library(stemsim_fit STATIC
  column_header.cpp
  measurement_csv.cpp
  branches.cpp
  contact_mapping.cpp
  least_squares.cpp
  damage_detection.cpp
  sample_statistics.cpp
  samples_report.cpp
  fit_quality.cpp
  virgin_fit.cpp
  law_replay.cpp
  plasticity_fit.cpp
  contact_fit.cpp
  params_yaml.cpp
  fit_plot.cpp)
target_link_libraries(stemsim_fit PUBLIC stemsim_core stemsim_contact stemsim_output fmt::fmt)
