// Contact highlight: after a self-contact stop the two links that touched are
// drawn red, so the frame shows where the robot would have hit itself.
#pragma once

#include <vector>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace odori {

// Opaque saturated red, with some emission so it reads as red in shade too
// (the robot is white, silver and blue; the ghost green; the human orange).
inline constexpr float kContactRgba[4] = {0.95f, 0.05f, 0.05f, 1.0f};
inline constexpr float kContactEmission = 0.3f;

// Recolours kContactRgba (untextured) every geom already in `scene` that is a
// model geom (objtype mjOBJ_GEOM) of one of `body_ids`. Geoms added as
// decoration (ghost, skeleton) are left alone. @pre mjv_updateScene has filled
// `scene` from `m`. Returns the number of geoms recoloured.
int HighlightBodies(const mjModel* m, const std::vector<int>& body_ids, mjvScene* scene);

}  // namespace odori
