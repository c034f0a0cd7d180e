# Google Benchmark programs: speed targets are measured here, never in tests.
# odori_add_bench(NAME SOURCE LIBS...) adds one program; each pipeline area
# declares its own in bench/<area>.cmake.
function(odori_add_bench name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE benchmark::benchmark odori_warnings ${ARGN})
endfunction()

file(GLOB bench_areas CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(area ${bench_areas})
  include(${area})
endforeach()
