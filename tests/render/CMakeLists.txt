odori_add_test(render_test
  SOURCES
    contact_highlight_test.cc
    contact_sheet_test.cc
    frame_schedule_test.cc
    offscreen_renderer_test.cc
    overlay_test.cc
    png_writer_test.cc
    render_replay_test.cc
    stage_render_test.cc
    video_encoder_test.cc
  LIBS odori::render
  LABELS render)
