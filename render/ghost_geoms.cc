#include "render/ghost_geoms.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace odori {
namespace {

// Largest displacement of any point of geom `g` between the two poses [m].
double GeomDisplacement(const mjModel* m, const mjData* a, const mjData* b, int g) {
  double shift = 0.0;
  for (int i = 0; i < 3; ++i) shift += std::pow(a->geom_xpos[3 * g + i] - b->geom_xpos[3 * g + i], 2);
  double rotation = 0.0;
  for (int i = 0; i < 9; ++i)
    rotation = std::max(rotation, std::abs(a->geom_xmat[9 * g + i] - b->geom_xmat[9 * g + i]));
  // |R_a p - R_b p| <= |R_a - R_b|_F |p| <= 3 max|dR| rbound
  return std::sqrt(shift) + 3.0 * rotation * m->geom_rbound[g];
}

}  // namespace

int AddGhostGeoms(const mjModel* m, const mjData* actual, mjData* ghost, const mjvOption* option,
                  mjvScene* scene) {
  const int first = scene->ngeom;
  mjv_addGeoms(m, ghost, option, nullptr, mjCAT_DYNAMIC, scene);
  // keep the geoms that moved away from the robot, recoloured: one flat
  // translucent colour, no texture, not pickable
  int kept = first;
  for (int i = first; i < scene->ngeom; ++i) {
    mjvGeom g = scene->geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 &&
        GeomDisplacement(m, actual, ghost, g.objid) < kGhostHideDistanceM) {
      continue;
    }
    for (int c = 0; c < 4; ++c) g.rgba[c] = kGhostRgba[c];
    g.texid = -1;
    g.objtype = mjOBJ_UNKNOWN;
    g.objid = -1;
    g.segid = -1;
    g.category = mjCAT_DECOR;
    g.emission = 0.2f;
    g.reflectance = 0.0f;
    g.transparent = 1;
    scene->geoms[kept++] = g;
  }
  scene->ngeom = kept;
  return kept - first;
}

}  // namespace odori
