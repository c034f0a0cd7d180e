// The retargeted human skeleton drawn as thin capsules between joint centres.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace odori {

inline constexpr float kSkeletonRgba[4] = {1.0f, 0.6f, 0.1f, 1.0f};  // opaque orange
inline constexpr double kSkeletonRadiusM = 0.012;                    // capsule radius [m]
inline constexpr double kMinSegmentM = 1e-6;                         // shorter segments are skipped [m]

using Segment = std::pair<Eigen::Vector3d, Eigen::Vector3d>;  // endpoints in the world [m]

// Adds one capsule per segment (decor, not pickable) while the scene has
// room. Returns the number added.
int AddSkeletonGeoms(const std::vector<Segment>& segments, mjvScene* scene);

}  // namespace odori
