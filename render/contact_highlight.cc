#include "render/contact_highlight.h"

#include <mujoco/mujoco.h>

#include <algorithm>

namespace odori {

int HighlightBodies(const mjModel* m, const std::vector<int>& body_ids, mjvScene* scene) {
  if (body_ids.empty()) return 0;
  int recoloured = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    mjvGeom& g = scene->geoms[i];
    if (g.objtype != mjOBJ_GEOM || g.objid < 0 || g.objid >= m->ngeom) continue;
    const int body = m->geom_bodyid[g.objid];
    if (std::find(body_ids.begin(), body_ids.end(), body) == body_ids.end()) continue;
    // a flat colour: the material's texture would tint it
    std::copy(kContactRgba, kContactRgba + 4, g.rgba);
    g.texid = -1;
    g.emission = kContactEmission;
    g.transparent = 0;
    ++recoloured;
  }
  return recoloured;
}

}  // namespace odori
