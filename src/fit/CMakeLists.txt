# odori::fit: the constrained B-spline fit (alm, ipopt, thesis, none), the
# certificate and refinement. Sources are globbed: several engineers add files here.
file(GLOB odori_fit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(odori_fit ${odori_fit_sources})
add_library(odori::fit ALIAS odori_fit)
target_include_directories(odori_fit PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_fit
  PUBLIC odori::spline odori::signal odori::robot Eigen3::Eigen Ceres::ceres Threads::Threads
  PRIVATE odori_warnings PkgConfig::IPOPT)
