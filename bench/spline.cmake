# Spline kernels (evaluation at 200 Hz, exact velocity peaks, subdivision) and
# hierarchical refinement on the real CMU clips.
#   spline_bench                   Google Benchmark timings
#   spline_bench --refine_report   per clip: RMS / max error at levels 0, 1, 2,
#                                  windows, free control points, extra time
odori_add_bench(spline_bench ${CMAKE_CURRENT_SOURCE_DIR}/spline_bench.cc odori::spline odori::signal odori::fit
  odori::motion odori::robot)
