odori_add_test(signal_test
  SOURCES
    fir_design_test.cc
    zero_crossings_test.cc
    zero_phase_filter_test.cc
  LIBS odori::signal
  LABELS signal)
