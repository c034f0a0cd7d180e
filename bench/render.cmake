# Render speed, end to end (draw, PNG frames, H.264 through ffmpeg, contact
# sheet) on scenes/stage.xml: frames per second at 640x480 and 1280x720.
odori_add_bench(render_bench ${CMAKE_CURRENT_SOURCE_DIR}/render_bench.cc odori::render)
