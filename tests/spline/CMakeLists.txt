odori_add_test(spline_test
  SOURCES
    cubic_spline_test.cc
    sample_weights_test.cc
    span_polynomial_test.cc
    spline_extrema_test.cc
    subdivide_test.cc
  LIBS odori::spline
  LABELS spline)
