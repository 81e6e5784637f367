# Bulk measurement (physics.md §6, interface.md "Bulk, baler and restart"): bulk density and
# pressure ahead of a pressing link, the Faborode-O'Callaghan fit of pressure vs density and
# the relaxation of a hold.
add_library(stemsim_bulk STATIC bulk_meter.cpp faborode_fit.cpp bulk_report.cpp)
target_link_libraries(stemsim_bulk PUBLIC stemsim_model stemsim_fit stemsim_output fmt::fmt
  nlohmann_json::nlohmann_json)
