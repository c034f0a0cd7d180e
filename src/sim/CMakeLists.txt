# odori::sim: the replay of a reference on the simulated HRP-2 (servos,
# torque-speed envelope, tracking-error stop, contact report).
add_library(odori_sim
  contact_monitor.cc
  replay.cc
  servo.cc
  stop_rule.cc)
add_library(odori::sim ALIAS odori_sim)
target_include_directories(odori_sim PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_sim
  PUBLIC odori::robot Eigen3::Eigen mujoco::mujoco
  PRIVATE odori_warnings)
