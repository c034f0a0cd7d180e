# Replay speed: simulated seconds per wall second on models/hrp2_upper.xml.
odori_add_bench(replay_bench ${CMAKE_CURRENT_SOURCE_DIR}/replay_bench.cc odori::sim)
