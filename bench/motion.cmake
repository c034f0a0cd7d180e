# Motion input: parse + retarget of the 63 s Bandai clip (the issue's speed
# target: well under a second). `retarget_bench --clip_report` prints the
# per-clip figures of the issue's closing note instead.
odori_add_bench(retarget_bench ${CMAKE_CURRENT_SOURCE_DIR}/retarget_bench.cc odori::motion odori::robot)
