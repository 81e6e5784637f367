# A baler's feed (README "Square baler"): charges of new stems placed among the stems already
# there, when they arrive (each crank revolution, plunger retracted), the grown state, and what
# each stroke measured.
add_library(stemsim_feed STATIC fed_charge.cpp feed_schedule.cpp grown_state.cpp stroke_log.cpp)
target_link_libraries(stemsim_feed PUBLIC stemsim_model stemsim_stems stemsim_bulk stemsim_output
  fmt::fmt nlohmann_json::nlohmann_json)
