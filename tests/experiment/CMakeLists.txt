# Config, overrides and result-file formats: no stage libraries needed.
odori_add_test(experiment_config_test
  SOURCES config_test.cc csv_table_test.cc error_report_test.cc progress_test.cc results_dir_test.cc results_index_test.cc
  LIBS odori::experiment_config)

# Formats and the whole pipeline over the real stages.
if(TARGET odori_experiment)
  odori_add_test(experiment_test
    SOURCES spline_json_test.cc result_files_test.cc summary_test.cc plots_test.cc pipeline_test.cc
      servo_torque_caps_test.cc human_skeleton_test.cc demo_collision_test.cc performed_level_test.cc
    LIBS odori::experiment)

  # odori export: hrpsys patterns and CSV from a results directory (issue 16)
  odori_add_test(export_test SOURCES export_test.cc LIBS odori::experiment)
  if(TARGET odori)
    target_compile_definitions(export_test PRIVATE ODORI_BINARY="$<TARGET_FILE:odori>")
    add_dependencies(export_test odori)
  endif()

  # report.html and index.html (issue 16); the browser test is tests/browser/
  odori_add_test(report_html_test SOURCES report_html_test.cc LIBS odori::experiment)
endif()
