# Self-contained HTML reports (table + inline-SVG plots) for regress and sweep.
add_library(stemsim_report STATIC html_report.cpp report_assets.cpp)
target_link_libraries(stemsim_report PUBLIC stemsim_core nlohmann_json::nlohmann_json fmt::fmt)
