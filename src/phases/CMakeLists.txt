# Run phases (settle, compress, hold): when each ends, whether the machine motions run, and the
# quasi-static watch (kinetic / elastic energy while a machine moves).
add_library(stemsim_phases STATIC phase_controller.cpp quasi_static_watch.cpp)
target_link_libraries(stemsim_phases PUBLIC stemsim_model fmt::fmt nlohmann_json::nlohmann_json)
