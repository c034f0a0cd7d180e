# odori::robot: the HRP-2 MJCF in MuJoCo (joint table, hand kinematics,
# inverse dynamics) and its text report.
add_library(odori_robot
  joint_table_report.cc
  mujoco_error.cc
  mujoco_inverse_dynamics.cc
  robot_model.cc
  convex_distance.cc
  self_collision.cc)
add_library(odori::robot ALIAS odori_robot)
target_include_directories(odori_robot PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_robot
  PUBLIC Eigen3::Eigen mujoco::mujoco Threads::Threads
  PRIVATE odori_warnings)
