# HRP-2 whole-body joint order and standing pose, read by `odori export`
# (src/experiment/joint_order.h, LoadJointOrder). The .pos and CSV columns
# follow `joints` in this order; a joint the results' spline.json moves takes
# the spline, every other joint (the legs here) holds `pose_rad`.
#
# Robot: the standard HRP-2 (No.14, "small" model without finger joints),
# 30 joints: 2 x 6 legs, 2 chest, 2 neck, 2 x 7 arms (shoulder pitch, roll,
# yaw, elbow, wrist yaw, wrist pitch, gripper), the numbering odori's model
# uses (models/README.md "Conventions": xARM_JOINT6 is the hand).
#
# Sources of the order (read, not copied):
#  - jrl-umi3218/jrl-walkgen, src/data/HRP2LinkJointRank.xml: RLEG_JOINT0..5,
#    LLEG_JOINT0..5, CHEST_JOINT0..1, HEAD_JOINT0..1, RARM_JOINT0..6,
#    LARM_JOINT0..6 at configuration ranks 6..35 (0..5 are the free-flyer
#    waist), then RHAND_JOINT0..4, LHAND_JOINT0..4 (the 40-joint full model).
#  - stack-of-tasks/sot-torque-control,
#    python/dynamic_graph/sot/torque_control/tests/robot_data_test.py,
#    mapJointNameToID: HRP-2 No.14 joints 0..29 = rhy rhr rhp rk rap rar,
#    lhy .. lar, ty tp, hy hp, rsp rsr rsy re rwy rwp rh, lsp .. lh (the same
#    order, 30 joints; its joint limits are odori's [NO14] source).
#  - stack-of-tasks/sot-hrp2, src/dynamic_graph/sot/hrp2_14/seqplay.py,
#    convert(): reads an OpenHRP HRP-2 <name>.pos and takes columns 1..30 as
#    these 30 joints after the free flyer, i.e. the .pos uses this order;
#    src/dynamic_graph/sot/hrp2/hrp2.py smallToFull() appends the 10 finger
#    joints at the end, so the small model is the first 30 ranks above.
# If the robot's hrpsys model (the VRML that SequencePlayer loads) has the 10
# finger joints too, append RHAND_JOINT0..4 and LHAND_JOINT0..4 (pose 0) and
# set num_joints: 40: SequencePlayer reads exactly numJoints() angles per line.
#
# Standing pose: the half-sitting pose `halfSitting` of stack-of-tasks/sot-hrp2,
# src/dynamic_graph/sot/hrp2_14/robot.py.in (free flyer z = 0.648702 m; legs
# 0, 0, -26, 50, -24, 0 deg; chest and head 0; arms 15, -/+10, 0, -30, 0, 0 deg
# and gripper 0.1 rad). The chest, head and arm values are only used for a
# joint the spline does not move (every upper-body joint of
# models/hrp2_upper.xml is in spline.json).
#
# Keys (strict: unknown keys, a missing key, a duplicate joint or a value that
# is not a number is an error naming this file and the line):
#   robot       text, for the reader
#   num_joints  the robot model's joint count; must equal the length of joints
#   joints      list of {name, pose_rad}: whole-body order, pose [rad]
robot: HRP-2 No.14 (small model, 30 joints)
num_joints: 30
joints:
  # right leg: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll
  - {name: RLEG_JOINT0, pose_rad: 0.0}
  - {name: RLEG_JOINT1, pose_rad: 0.0}
  - {name: RLEG_JOINT2, pose_rad: -0.453786}
  - {name: RLEG_JOINT3, pose_rad: 0.872665}
  - {name: RLEG_JOINT4, pose_rad: -0.418879}
  - {name: RLEG_JOINT5, pose_rad: 0.0}
  # left leg
  - {name: LLEG_JOINT0, pose_rad: 0.0}
  - {name: LLEG_JOINT1, pose_rad: 0.0}
  - {name: LLEG_JOINT2, pose_rad: -0.453786}
  - {name: LLEG_JOINT3, pose_rad: 0.872665}
  - {name: LLEG_JOINT4, pose_rad: -0.418879}
  - {name: LLEG_JOINT5, pose_rad: 0.0}
  # chest yaw, pitch; neck yaw, pitch
  - {name: CHEST_JOINT0, pose_rad: 0.0}
  - {name: CHEST_JOINT1, pose_rad: 0.0}
  - {name: HEAD_JOINT0, pose_rad: 0.0}
  - {name: HEAD_JOINT1, pose_rad: 0.0}
  # right arm: shoulder pitch, roll, yaw, elbow, wrist yaw, wrist pitch, gripper
  - {name: RARM_JOINT0, pose_rad: 0.261799}
  - {name: RARM_JOINT1, pose_rad: -0.17453}
  - {name: RARM_JOINT2, pose_rad: 0.0}
  - {name: RARM_JOINT3, pose_rad: -0.523599}
  - {name: RARM_JOINT4, pose_rad: 0.0}
  - {name: RARM_JOINT5, pose_rad: 0.0}
  - {name: RARM_JOINT6, pose_rad: 0.1}
  # left arm
  - {name: LARM_JOINT0, pose_rad: 0.261799}
  - {name: LARM_JOINT1, pose_rad: 0.17453}
  - {name: LARM_JOINT2, pose_rad: 0.0}
  - {name: LARM_JOINT3, pose_rad: -0.523599}
  - {name: LARM_JOINT4, pose_rad: 0.0}
  - {name: LARM_JOINT5, pose_rad: 0.0}
  - {name: LARM_JOINT6, pose_rad: 0.1}
