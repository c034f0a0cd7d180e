#include "render/skeleton_geoms.h"

#include <mujoco/mujoco.h>

namespace odori {

int AddSkeletonGeoms(const std::vector<Segment>& segments, mjvScene* scene) {
  int added = 0;
  for (const Segment& s : segments) {
    if (scene->ngeom >= scene->maxgeom) break;
    if ((s.second - s.first).norm() < kMinSegmentM) continue;
    // a capsule of fixed radius from one joint centre to the next
    mjvGeom* g = scene->geoms + scene->ngeom;
    mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, kSkeletonRgba);
    mjv_makeConnector(g, mjGEOM_CAPSULE, kSkeletonRadiusM, s.first.x(), s.first.y(), s.first.z(),
                      s.second.x(), s.second.y(), s.second.z());
    g->category = mjCAT_DECOR;
    g->objtype = mjOBJ_UNKNOWN;
    g->objid = -1;
    g->segid = -1;
    ++scene->ngeom;
    ++added;
  }
  return added;
}

}  // namespace odori
