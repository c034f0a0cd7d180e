# odori::render: off-screen drawing of replays (OSMesa + MuJoCo's renderer),
# PNG frames, the MP4 through the ffmpeg program, the contact sheet.
# Links libOSMesa only, never libGL (see osmesa_context.h).
add_library(odori_render
  contact_highlight.cc
  contact_sheet.cc
  frame_schedule.cc
  ghost_geoms.cc
  offscreen_renderer.cc
  osmesa_context.cc
  overlay.cc
  png_reader.cc
  png_writer.cc
  render_replay.cc
  scene_model.cc
  skeleton_geoms.cc
  video_encoder.cc)
add_library(odori::render ALIAS odori_render)
target_include_directories(odori_render PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_render
  PUBLIC Eigen3::Eigen mujoco::mujoco PkgConfig::OSMESA PNG::PNG Threads::Threads
  PRIVATE odori_warnings)
