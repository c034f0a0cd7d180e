# A valid config whose run fails with exit 2: fit.joints names a joint the
# HRP-2 model lacks (checked against the model when the run starts).
name: unknown_joint
motion: {source: "builtin:demo"}
fit:
  joints: [RARM_JOINT0, NOT_A_JOINT]
