#!/usr/bin/python3
"""make_bvh_inputs.py OUT_DIR: the fuzz harnesses' synthetic BVH inputs.

No BVH file is committed (real clips stay in ../shared/mocap); CMake runs
this at configure time and the replay tests and run_fuzzer.sh read:
  OUT_DIR/seeds/bvh/minimal_cmu.bvh           a CMU-named 10-joint skeleton, 3 frames
  OUT_DIR/seeds/retarget/minimal_cmu.bvh      the same
  OUT_DIR/seeds/retarget/minimal_cmu_trim.bvh the same with a `#trim 0.02` line
                                              (the retarget harness's trim prefix)
  OUT_DIR/regressions/bvh/frames-980000-allocates-1.6GB.bvh
      a 34-node chain claiming 980000 frames over one row: the parser once
      set aside rows for the claim (1.6 GB) before reading them
  OUT_DIR/regressions/retarget/frame-time-1e300.bvh
      the minimal skeleton at Frame Time 1e300: a float-to-int overflow in
      the resampler once (UBSan)
Same bytes on every run; files are rewritten only when they change.
"""
import os
import sys

XYZ_ROT = "Xposition Yposition Zposition Zrotation Yrotation Xrotation"
ZXY = "Zrotation Xrotation Yrotation"

# (name, offset, children or end-site offset) of the minimal CMU-named skeleton
ARM_R = ("rShldr", "-0.18 0.2 0", [("rForeArm", "-0.25 0 0", [("rHand", "-0.25 0 0", "-0.08 0 0")])])
ARM_L = ("lShldr", "0.18 0.2 0", [("lForeArm", "0.25 0 0", [("lHand", "0.25 0 0", "0.08 0 0")])])
CHEST = ("chest", "0 0.3 0", [("head", "0 0.25 0", "0 0.1 0"), ARM_R, ARM_L])
# three frames: hip position and rotation, then chest, head, right arm, left arm (ZXY each)
FRAMES = [
    "0 0.9 0 0 0 0 0 0 0 0 0 0 -80 0 0 -10 20 0 0 0 0 80 0 0 10 -20 0 0 0 0",
    "0.01 0.9 0 5 2 1 3 1 0 2 0 1 -60 10 5 -15 40 0 5 0 0 60 -10 -5 15 -40 0 -5 0 0",
    "0.02 0.91 0 10 4 2 6 2 0 4 0 2 -40 20 10 -20 60 0 10 0 0 40 -20 -10 20 -60 0 -10 0 0",
]


def joint_lines(joint, depth):
    name, offset, rest = joint
    pad = "\t" * depth
    lines = [pad + "JOINT " + name, pad + "{", pad + "\tOFFSET " + offset, pad + "\tCHANNELS 3 " + ZXY]
    if isinstance(rest, str):
        lines += [pad + "\tEnd Site", pad + "\t{", pad + "\t\tOFFSET " + rest, pad + "\t}"]
    else:
        for child in rest:
            lines += joint_lines(child, depth + 1)
    return lines + [pad + "}"]


def minimal_cmu(frame_time):
    lines = ["HIERARCHY", "ROOT hip", "{", "\tOFFSET 0 0 0", "\tCHANNELS 6 " + XYZ_ROT]
    lines += joint_lines(CHEST, 1)
    lines += ["}", "MOTION", "Frames: %d" % len(FRAMES), "Frame Time: " + frame_time] + FRAMES
    return "\n".join(lines) + "\n"


def long_chain(joints, frames_claimed):
    lines = ["HIERARCHY", "ROOT r", "{", "OFFSET 0 0 0", "CHANNELS 6 " + XYZ_ROT]
    for j in range(joints):
        lines += ["JOINT j%d" % j, "{", "OFFSET 0 1 0", "CHANNELS 6 " + XYZ_ROT]
    lines += ["End Site", "{", "OFFSET 0 1 0", "}"] + ["}"] * (joints + 1)
    lines += ["MOTION", "Frames: %d" % frames_claimed, "Frame Time: 0.01", " ".join(["0"] * (6 * (joints + 1)))]
    return "\n".join(lines) + "\n"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def main(argv):
    if len(argv) != 2:
        raise SystemExit(__doc__)
    out = argv[1]
    seed = minimal_cmu("0.0333333")
    write(os.path.join(out, "seeds", "bvh", "minimal_cmu.bvh"), seed)
    write(os.path.join(out, "seeds", "retarget", "minimal_cmu.bvh"), seed)
    write(os.path.join(out, "seeds", "retarget", "minimal_cmu_trim.bvh"), "#trim 0.02\n" + seed)
    write(os.path.join(out, "regressions", "bvh", "frames-980000-allocates-1.6GB.bvh"), long_chain(33, 980000))
    write(os.path.join(out, "regressions", "retarget", "frame-time-1e300.bvh"), minimal_cmu("1e300"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
