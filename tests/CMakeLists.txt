# Tests mirror the source tree; each folder adds its own test programs with
# odori_add_test(NAME SOURCES... LIBS libs... [LABELS labels...]).
add_library(odori_test_support INTERFACE)
target_include_directories(odori_test_support INTERFACE ${ODORI_SOURCE_ROOT}/tests ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_test_support INTERFACE GTest::gtest GTest::gmock GTest::gtest_main odori_warnings)

function(odori_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE odori_test_support ${arg_LIBS})
  # tests find the repo (models/, ../shared) from the source root, wherever ctest runs
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${arg_LABELS}")
endfunction()

foreach(dir spline signal robot motion fit sim render experiment cli fuzz browser sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
