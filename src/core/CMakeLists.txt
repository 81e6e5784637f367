add_library(stemsim_core STATIC input_error.cpp atomic_file.cpp)
target_include_directories(stemsim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stemsim_core PUBLIC Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
target_compile_definitions(stemsim_core PUBLIC STEMSIM_VERSION="${PROJECT_VERSION}"
  STEMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
