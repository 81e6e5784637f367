# stemsim_bench: the 20k-segment bed benchmark (bench/README.md). Not a test.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stemsim_bench.cpp)
  add_executable(stemsim_bench
    stemsim_bench.cpp
    bench_scene.cpp
    broadphase_probe.cpp
    bullet_narrowphase.cpp
    own_narrowphase.cpp
    stage_figures.cpp
  )
  target_link_libraries(stemsim_bench PRIVATE stemsim_sim fmt::fmt OpenMP::OpenMP_CXX
    PkgConfig::BULLET)
  target_compile_definitions(stemsim_bench PRIVATE
    STEMSIM_BENCH_YAML="${CMAKE_CURRENT_SOURCE_DIR}/bench-box.yaml")
endif()
