# odori_experiment_config: configs, overrides and result-file formats; needs
# only yaml-cpp, nlohmann_json and the stage headers (no stage libraries), so
# it builds and tests while the stages are still being written.
add_library(odori_experiment_config
  atomic_file.cc
  config.cc
  csv_table.cc
  error_report.cc
  html_text.cc
  number_format.cc
  progress.cc
  report_html.cc
  results_dir.cc
  results_index.cc
  run_digest.cc
  yaml_text.cc
)
add_library(odori::experiment_config ALIAS odori_experiment_config)
target_include_directories(odori_experiment_config PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_experiment_config
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads odori::text
  PRIVATE odori_warnings)

# odori_experiment: the pipeline over every stage library.
set(odori_experiment_stages odori_spline odori_robot odori_motion odori_fit odori_sim odori_render)
set(odori_experiment_ready TRUE)
foreach(stage ${odori_experiment_stages})
  if(NOT TARGET ${stage})
    set(odori_experiment_ready FALSE)
    message(STATUS "odori_experiment: ${stage} is not defined yet; building only odori_experiment_config")
  endif()
endforeach()
if(odori_experiment_ready)
  add_library(odori_experiment
    commands.cc
    export_command.cc
    hrpsys_pattern.cc
    human_skeleton.cc
    joint_order.cc
    performed_level.cc
    pipeline.cc
    plots.cc
    result_files.cc
    retarget_report.cc
    servo_torque_caps.cc
    spline_json.cc
    subprocess.cc
    summary.cc
    sweep_cells.cc
    sweep_command.cc
    sweep_local.cc
    sweep_report.cc
    sweep_slurm.cc
    sweep_spec.cc
  )
  add_library(odori::experiment ALIAS odori_experiment)
  target_include_directories(odori_experiment PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
  target_link_libraries(odori_experiment
    PUBLIC odori::experiment_config odori::spline odori::robot odori::motion odori::fit odori::sim odori::render
           yaml-cpp nlohmann_json::nlohmann_json
    PRIVATE odori_warnings)
endif()
