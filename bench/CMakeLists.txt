if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stemsim_bench.cpp)
  add_executable(stemsim_bench stemsim_bench.cpp)
  target_link_libraries(stemsim_bench PRIVATE stemsim_sim)
endif()
