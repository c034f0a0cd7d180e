#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora (generated, never committed).

  gen_corpus.py OUT_DIR [HARNESS...]     (default: bvh retarget config dialect)

OUT_DIR/<harness>/ receives:
  bvh, retarget  every clip of the mocap folder ($ODORI_MOCAP_DIR, default
                 <source root>/../shared/mocap) cut to its hierarchy plus the
                 first 1, 5 or 20 frames, with Frames: fixed to match (bvh
                 also gets each cut with a second Frame Time, retarget with
                 a "#trim 0.05" first line);
  config         every experiments/**/*.yaml, its paths made relative to the
                 source root (the harness's base directory), alone and with a
                 "#overrides" section of --set lines;
  dialect        every *.yaml in the repository with a top-level segments:
                 key, and the built-in CMU and Bandai dialects written as
                 dialect files in block and flow style, with and without axes.
Stdlib only. Files are named by content, so reruns overwrite, never pile up.
"""
import hashlib
import os
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
MOCAP = os.environ.get("ODORI_MOCAP_DIR", os.path.join(ROOT, "..", "shared", "mocap"))
SKIP_DIRS = {".git", "results"}


def write(out_dir, harness, stem, text):
    d = os.path.join(out_dir, harness)
    os.makedirs(d, exist_ok=True)
    data = text.encode("utf-8", "surrogateescape") if isinstance(text, str) else text
    name = "%s-%s" % (stem, hashlib.sha1(data).hexdigest()[:10])
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)
    return 1


def mocap_clips():
    if not os.path.isdir(MOCAP):
        print("gen_corpus: no mocap folder %s; bvh/retarget get no clip seeds" % MOCAP, file=sys.stderr)
        return []
    return sorted(os.path.join(MOCAP, f) for f in os.listdir(MOCAP) if f.endswith(".bvh"))


def cut_clip(text, frames, frame_time=None):
    """The hierarchy and the first `frames` rows, Frames: set to match."""
    lines = text.splitlines()
    m = next(i for i, l in enumerate(lines) if l.strip() == "MOTION")
    t = next(i for i in range(m + 1, len(lines)) if lines[i].strip().startswith("Frame Time:"))
    rows = [l for l in lines[t + 1:] if l.strip()][:frames]
    time_line = lines[t] if frame_time is None else "Frame Time: %s" % frame_time
    return "\n".join(lines[:m + 1] + ["Frames: %d" % len(rows), time_line] + rows) + "\n"


def gen_bvh(out_dir, harness):
    n = 0
    for path in mocap_clips():
        text = open(path, encoding="utf-8", errors="surrogateescape").read()
        stem = os.path.splitext(os.path.basename(path))[0]
        for frames in (1, 5, 20):
            n += write(out_dir, harness, "%s-%d" % (stem, frames), cut_clip(text, frames))
            if harness == "bvh":
                n += write(out_dir, harness, "%s-%d-ft" % (stem, frames), cut_clip(text, frames, "0.005"))
            elif frames > 1:  # retarget: also with a trimmed lead-in (the harness's "#trim" line)
                n += write(out_dir, harness, "%s-%d-trim" % (stem, frames), "#trim 0.05\n" + cut_clip(text, frames))
    return n


def relative_to_root(value, config_dir):
    if value.startswith("builtin:") or value in ('""', "''", ""):
        return value
    quoted = value[:1] in "\"'" and value[-1:] == value[:1]
    raw = value[1:-1] if quoted else value
    if os.path.isabs(raw):
        return value
    return os.path.relpath(os.path.normpath(os.path.join(config_dir, raw)), ROOT)


OVERRIDE_SETS = [
    ["fit.limits.velocity.scale=0.8", "refine.levels=0"],
    ["motion.source=builtin:demo", "fit.joints=[RARM_JOINT0, RARM_JOINT3]"],
    ["fit.limits={velocity: {scale: 0.9, mode: thesis}, torque: {scale: null}}", "render.enabled=false"],
    ["fit.hand.intervals_s=[[0, 1.5], [2, 3]]", "motion.duration_s=null", "quick.duration_s=2"],
]


def gen_config(out_dir, harness):
    n = 0
    configs = []
    for d, dirs, files in os.walk(os.path.join(ROOT, "experiments")):
        dirs.sort()
        configs += [os.path.join(d, f) for f in sorted(files) if f.endswith(".yaml")]
    path_key = re.compile(r"^(\s*(?:source|dialect_file|model|scene):\s*)(\S.*?)\s*$")
    for i, path in enumerate(configs):
        lines = []
        for line in open(path, encoding="utf-8", errors="surrogateescape").read().splitlines():
            m = path_key.match(line)
            if m:
                line = m.group(1) + relative_to_root(m.group(2), os.path.dirname(path))
            lines.append(line)
        text = "\n".join(lines) + "\n"
        stem = os.path.relpath(path, ROOT).replace("/", "_")[:-5]
        n += write(out_dir, harness, stem, text)
        overrides = OVERRIDE_SETS[i % len(OVERRIDE_SETS)]
        n += write(out_dir, harness, stem + "-set", text + "#overrides\n" + "\n".join(overrides) + "\n")
    for k, overrides in enumerate(OVERRIDE_SETS):
        n += write(out_dir, harness, "overrides-only-%d" % k, "#overrides\n" + "\n".join(overrides) + "\n")
    return n


CMU = ["hip", "chest", "head", "rShldr", "rForeArm", "rHand", "lShldr", "lForeArm", "lHand"]
BANDAI = ["Hips", "Chest", "Head", "UpperArm_R", "LowerArm_R", "Hand_R", "UpperArm_L", "LowerArm_L", "Hand_L"]
SEGMENTS = ["pelvis", "chest", "head", "right_upper_arm", "right_forearm", "right_hand",
            "left_upper_arm", "left_forearm", "left_hand"]
BANDAI_AXES = {"pelvis": ("+X", "-Y"), "chest": ("+X", "+Z"), "head": ("+X", "+Z")}


def dialect_text(joints, axes, flow):
    if flow:
        text = "segments: {%s}\n" % ", ".join("%s: %s" % (s, j) for s, j in zip(SEGMENTS, joints))
        if axes:
            text += "axes: {%s}\n" % ", ".join("%s: {up: '%s', left: '%s'}" % (s, u, l) for s, (u, l) in axes.items())
        return text
    text = "segments:\n" + "".join("  %s: %s\n" % (s, j) for s, j in zip(SEGMENTS, joints))
    if axes:
        text += "axes:\n" + "".join('  %s:\n    up: "%s"\n    left: "%s"\n' % (s, u, l) for s, (u, l) in axes.items())
    return text


def gen_dialect(out_dir, harness):
    n = 0
    for d, dirs, files in os.walk(ROOT):
        dirs[:] = sorted(x for x in dirs if x not in SKIP_DIRS and not x.startswith("build"))
        for f in sorted(files):
            if not f.endswith((".yaml", ".yml")):
                continue
            path = os.path.join(d, f)
            text = open(path, encoding="utf-8", errors="surrogateescape").read()
            if re.search(r"^segments:", text, re.M):
                n += write(out_dir, harness, "repo-" + f[:-5], text)
    for flow in (False, True):
        style = "flow" if flow else "block"
        n += write(out_dir, harness, "cmu-" + style, dialect_text(CMU, {}, flow))
        n += write(out_dir, harness, "cmu-axes-" + style,
                   dialect_text(CMU, {"pelvis": ("+Y", "+X"), "chest": ("+Y", "+X"), "head": ("+Y", "+X")}, flow))
        n += write(out_dir, harness, "bandai-" + style, dialect_text(BANDAI, BANDAI_AXES, flow))
        n += write(out_dir, harness, "bandai-chest-" + style, dialect_text(BANDAI, {"chest": ("-Z", "+Y")}, flow))
    n += write(out_dir, harness, "anchors",
               "# anchors and comments\nsegments: &s\n" + "".join("  %s: %s  # %d\n" % (s, j, i)
               for i, (s, j) in enumerate(zip(SEGMENTS, CMU))) + "axes:\n  head: {up: +Z, left: -X}\n")
    return n


GENERATORS = {"bvh": gen_bvh, "retarget": gen_bvh, "config": gen_config, "dialect": gen_dialect}


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir = argv[1]
    for harness in argv[2:] or list(GENERATORS):
        if harness not in GENERATORS:
            print("gen_corpus: unknown harness %s (expected %s)" % (harness, " ".join(GENERATORS)), file=sys.stderr)
            return 2
        count = GENERATORS[harness](out_dir, harness)
        print("gen_corpus: %s: %d seeds in %s" % (harness, count, os.path.join(out_dir, harness)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
