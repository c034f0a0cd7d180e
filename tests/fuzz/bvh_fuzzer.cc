// libFuzzer harness: ParseBvhString on arbitrary text. MotionInputError is
// the expected rejection; any other exception, a sanitizer report or a
// parsed clip that breaks BvhClip's documented invariants is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "motion/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  odori::BvhClip clip;
  try {
    clip = odori::ParseBvhString(text, "fuzz.bvh");
  } catch (const odori::MotionInputError& e) {
    return FuzzRejected(e.what());  // the expected outcome for bad text
  }
  // what bvh.h promises of an accepted clip
  FUZZ_CHECK(!clip.joints.empty(), "no joints");
  FUZZ_CHECK(clip.frame_time_s > 0.0 && std::isfinite(clip.frame_time_s), "frame time %g", clip.frame_time_s);
  FUZZ_CHECK(clip.num_frames() >= 1 && clip.num_frames() <= odori::kBvhMaxFrames, "frames %d", clip.num_frames());
  FUZZ_CHECK(clip.motion.cols() == clip.num_channels, "motion has %ld columns for %d channels",
             static_cast<long>(clip.motion.cols()), clip.num_channels);
  FUZZ_CHECK(clip.motion.allFinite(), "non-finite motion value");
  int channels = 0;
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const odori::BvhJoint& joint = clip.joints[j];
    FUZZ_CHECK(joint.parent >= -1 && joint.parent < static_cast<int>(j), "joint %zu has parent %d", j, joint.parent);
    FUZZ_CHECK(joint.channels.size() <= 6, "joint %zu has %zu channels", j, joint.channels.size());
    FUZZ_CHECK(joint.first_channel == channels, "joint %zu starts at column %d, expected %d", j,
               joint.first_channel, channels);
    FUZZ_CHECK(joint.offset.allFinite() && joint.end_site.allFinite(), "joint %zu non-finite offset", j);
    FUZZ_CHECK(clip.JointIndex(joint.name) == static_cast<int>(j), "joint name %s not unique", joint.name.c_str());
    channels += static_cast<int>(joint.channels.size());
  }
  FUZZ_CHECK(channels == clip.num_channels, "channels sum to %d, num_channels %d", channels, clip.num_channels);
  return 0;
}
