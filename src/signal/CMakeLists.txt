# odori::signal: FIR design, zero-phase filtering, zero crossings (Eigen only).
add_library(odori_signal
  fir_design.cc
  zero_crossings.cc
  zero_phase_filter.cc
)
add_library(odori::signal ALIAS odori_signal)
target_include_directories(odori_signal PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_signal PUBLIC Eigen3::Eigen PRIVATE odori_warnings)
