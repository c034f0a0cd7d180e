odori_add_test(motion_test
  SOURCES
    angle_continuity_test.cc
    arm_ik_test.cc
    bvh_kinematics_test.cc
    bvh_test.cc
    demo_dance_test.cc
    real_clips_test.cc
    resample_test.cc
    retarget_test.cc
    skeleton_dialect_test.cc
    text_encoding_test.cc
    trajectory_csv_test.cc
  LIBS odori::motion odori::robot
  LABELS motion)
