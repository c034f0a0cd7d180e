segments:
  pelvis: Hips
  chest: Chest
  head: Head
  right_upper_arm: UpperArm_R
  right_forearm: LowerArm_R
  right_hand: Hand_R
  left_upper_arm: UpperArm_L
  left_forearm: LowerArm_L
  left_hand: Hand_L
axes:
  chest: [up, left]
