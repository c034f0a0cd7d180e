# odori_cli: the command line parsed into CliArgs (no stage libraries).
add_library(odori_cli cli_args.cc)
add_library(odori::cli ALIAS odori_cli)
target_include_directories(odori_cli PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_cli PUBLIC odori::experiment_config PRIVATE odori_warnings)

# the `odori` program at build/odori
if(TARGET odori_experiment)
  add_executable(odori main.cc)
  target_link_libraries(odori PRIVATE odori::cli odori::experiment odori_warnings)
  set_target_properties(odori PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
