#include "sim/contact_monitor.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>

namespace odori {

namespace {

std::string Name(const mjModel* m, int type, int id, const char* fallback) {
  const char* name = mj_id2name(m, type, id);
  return name != nullptr ? std::string(name) : fallback + std::to_string(id);
}

// A new body pair and its deepest contact so far in this scan.
struct Touch {
  std::pair<int, int> bodies;
  int geom1 = -1, geom2 = -1;  // of bodies.first, of bodies.second
  double dist = 0.0;
};

}  // namespace

int ContactMonitor::Scan(const mjModel* m, const mjData* d, double time_s) {
  // collect this step's new pairs, ordered by body ids for a stable output
  std::vector<Touch> fresh;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    if (contact.dist > 0.0) continue;  // inside the margin, not touching
    int g1 = contact.geom1, g2 = contact.geom2;
    int b1 = m->geom_bodyid[g1];
    int b2 = m->geom_bodyid[g2];
    if (b1 == 0 || b2 == 0 || b1 == b2) continue;  // world/floor or same link
    if (b1 > b2) {
      std::swap(b1, b2);
      std::swap(g1, g2);
    }
    const auto pair = std::make_pair(b1, b2);
    if (seen_.count(pair) != 0) continue;
    auto touch = std::find_if(fresh.begin(), fresh.end(), [&](const Touch& t) { return t.bodies == pair; });
    if (touch == fresh.end()) {
      fresh.push_back(Touch{pair, g1, g2, contact.dist});
    } else if (contact.dist < touch->dist) {
      *touch = Touch{pair, g1, g2, contact.dist};
    }
  }
  std::sort(fresh.begin(), fresh.end(), [](const Touch& a, const Touch& b) { return a.bodies < b.bodies; });

  // record each pair once, at its first touch
  for (const Touch& touch : fresh) {
    seen_.insert(touch.bodies);
    ContactEvent event;
    event.time_s = time_s;
    event.body1 = Name(m, mjOBJ_BODY, touch.bodies.first, "body");
    event.body2 = Name(m, mjOBJ_BODY, touch.bodies.second, "body");
    event.geom1 = Name(m, mjOBJ_GEOM, touch.geom1, "geom");
    event.geom2 = Name(m, mjOBJ_GEOM, touch.geom2, "geom");
    events_.push_back(event);
  }
  return static_cast<int>(fresh.size());
}

}  // namespace odori
