# Command-line parsing (no stage libraries needed).
odori_add_test(cli_args_test SOURCES cli_args_test.cc LIBS odori::cli)

if(TARGET odori)
  # the real binary on bad input: exit codes and messages
  odori_add_test(cli_exit_codes_test SOURCES cli_exit_codes_test.cc)
  target_compile_definitions(cli_exit_codes_test PRIVATE ODORI_BINARY="$<TARGET_FILE:odori>")
  add_dependencies(cli_exit_codes_test odori)

  # every class of bad input of issue 15: exit 2, one message, no .tmp-, <= 512 MB
  odori_add_test(bad_input_test SOURCES bad_input_test.cc)
  target_compile_definitions(bad_input_test PRIVATE ODORI_BINARY="$<TARGET_FILE:odori>")
  add_dependencies(bad_input_test odori)

  # smoke: the demo's first second rendered, then re-rendered
  add_test(NAME cli.render_smoke
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_smoke_test.sh $<TARGET_FILE:odori>
            ${CMAKE_BINARY_DIR}/test-runs/render_smoke
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(cli.render_smoke PROPERTIES LABELS "smoke;render" TIMEOUT 600)

  # CI servo checks: every experiment config, --quick --no-render (label experiments)
  file(GLOB_RECURSE odori_experiment_configs CONFIGURE_DEPENDS ${ODORI_SOURCE_ROOT}/experiments/*.yaml)
  list(FILTER odori_experiment_configs EXCLUDE REGEX "/experiments/sweeps/")  # sweeps, not run configs
  list(SORT odori_experiment_configs)
  foreach(config ${odori_experiment_configs})
    file(RELATIVE_PATH rel ${ODORI_SOURCE_ROOT} ${config})
    string(REGEX REPLACE "[/]" "__" run_dir ${rel})
    add_test(NAME experiment:${rel}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_experiment.sh $<TARGET_FILE:odori> ${rel}
              ${CMAKE_BINARY_DIR}/experiment-runs/${run_dir}
      WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
    set_tests_properties(experiment:${rel} PROPERTIES LABELS experiments TIMEOUT 900)
  endforeach()
endif()
