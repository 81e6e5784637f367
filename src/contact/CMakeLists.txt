# Contact laws (physics.md §2-3): pure functions and small value classes the solver calls per
# quadrature point.
add_library(stemsim_contact STATIC
  input_blame.cpp
  piecewise_cubic.cpp
  virgin_curve.cpp
  plastic_curve_set.cpp
  plastic_law.cpp
  point_laws.cpp
  damping.cpp
  normal_model.cpp
  series_split.cpp
  friction.cpp)
target_link_libraries(stemsim_contact PUBLIC stemsim_core)
