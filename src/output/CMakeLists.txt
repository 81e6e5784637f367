# Output writers: stems.csv, sensors.csv, VTK series, summary.json, SVG plots (interface.md).
add_library(stemsim_output STATIC
  number_format.cpp
  stems_csv.cpp
  sensors_csv.cpp
  vtk_xml.cpp
  vtk_series.cpp
  summary_json.cpp
  svg_plot.cpp)
target_link_libraries(stemsim_output PUBLIC stemsim_core nlohmann_json::nlohmann_json fmt::fmt)
