# One static library per concept folder; the app links them together.
set(STEMSIM_MODULES core scenario contact geometry machine model stems collision contact_stage
  output bulk feed sim checkpoint fit report phases)
foreach(module ${STEMSIM_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
