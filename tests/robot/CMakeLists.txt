odori_add_test(robot_test
  SOURCES
    collision_test.cc
    convex_distance_test.cc
    self_collision_test.cc
    hand_kinematics_test.cc
    inverse_dynamics_test.cc
    joint_table_test.cc
    mass_properties_test.cc
    model_load_error_test.cc
    mujoco_test_fixture_test.cc
    servo_hold_test.cc
    stage_scene_test.cc
  LIBS odori::robot
  LABELS robot)
