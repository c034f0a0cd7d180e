# Fuzz harnesses (issue 15): one LLVMFuzzerTestOneInput file per input format.
#  - every build: fuzz_<h>_replay links the harness with replay_main.cc and
#    ctest fuzz_regressions.<h> (labels unit;fuzz_regressions) feeds it the
#    committed minimal seeds (seeds/<h>/) and the found crashes
#    (regressions/<h>/);
#  - ODORI_FUZZ=ON (clang): fuzz_<h> is the libFuzzer binary and ctest
#    fuzz.<h> (label fuzz) fuzzes it for $ODORI_FUZZ_SECONDS (default 60) on
#    the generated corpus (run_fuzzer.sh; scripts/fuzz.sh runs them all).
set(odori_fuzz_libs_bvh odori::motion)
set(odori_fuzz_libs_retarget odori::motion odori::robot)
set(odori_fuzz_libs_config odori::experiment_config)
set(odori_fuzz_libs_dialect odori::motion)

# the driver main, compiled once for every harness
add_library(odori_fuzz_replay_main OBJECT replay_main.cc)
target_link_libraries(odori_fuzz_replay_main PRIVATE odori_warnings)

foreach(h bvh retarget config dialect)
  set(libs ${odori_fuzz_libs_${h}})
  set(ready TRUE)
  foreach(lib ${libs})
    string(REPLACE "odori::" "odori_" target ${lib})
    if(NOT TARGET ${target})
      set(ready FALSE)
    endif()
  endforeach()
  if(NOT ready)
    continue()
  endif()

  add_executable(fuzz_${h}_replay ${h}_fuzzer.cc $<TARGET_OBJECTS:odori_fuzz_replay_main>)
  target_include_directories(fuzz_${h}_replay PRIVATE ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
  target_link_libraries(fuzz_${h}_replay PRIVATE ${libs} odori_warnings)
  add_test(NAME fuzz_regressions.${h}
    COMMAND fuzz_${h}_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h}
            --optional ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h}
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(fuzz_regressions.${h} PROPERTIES LABELS "unit;fuzz_regressions" TIMEOUT 300)

  if(ODORI_FUZZ)
    add_executable(fuzz_${h} ${h}_fuzzer.cc)
    target_include_directories(fuzz_${h} PRIVATE ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
    target_link_libraries(fuzz_${h} PRIVATE ${libs} odori_warnings)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${h}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${h}> ${h} ${CMAKE_BINARY_DIR}
      WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
    # no TIMEOUT: libFuzzer's -max_total_time ($ODORI_FUZZ_SECONDS) bounds the run
    set_tests_properties(fuzz.${h} PROPERTIES LABELS fuzz)
  endif()
endforeach()
