# Checkpoints: the whole state of a run in one file, written atomically, read back bit-exactly
# (--resume, --from), and the rules for refusing one that does not fit.
add_library(stemsim_checkpoint STATIC checkpoint.cpp checkpoint_refusal.cpp)
target_link_libraries(stemsim_checkpoint PUBLIC stemsim_sim stemsim_output stemsim_core
  nlohmann_json::nlohmann_json fmt::fmt)
