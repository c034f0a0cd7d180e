# One test program for the whole fit folder (alm, certificate, thesis, refine).
file(GLOB odori_fit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
odori_add_test(fit_test SOURCES ${odori_fit_tests} LIBS odori::fit odori::spline odori::robot odori::motion LABELS fit)
