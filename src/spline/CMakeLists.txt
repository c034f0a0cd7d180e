# odori::spline: uniform cubic B-spline, depends on Eigen only (DESIGN.md §2).
add_library(odori_spline
  cubic_spline.cc
  sample_weights.cc
  span_polynomial.cc
  spline_extrema.cc
  subdivide.cc
)
add_library(odori::spline ALIAS odori_spline)
target_include_directories(odori_spline PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_spline PUBLIC Eigen3::Eigen PRIVATE odori_warnings)
