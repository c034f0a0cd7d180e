# Robot layer speed: inverse dynamics, mass matrix and hand kinematics on
# models/hrp2_upper.xml (the fit calls these per 200 Hz sample).
odori_add_bench(robot_bench ${CMAKE_CURRENT_SOURCE_DIR}/robot_bench.cc odori::robot)
