#include "sim/contact_monitor.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>

namespace odori {

namespace {

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name != nullptr ? std::string(name) : "body" + std::to_string(body);
}

}  // namespace

int ContactMonitor::Scan(const mjModel* m, const mjData* d, double time_s) {
  // collect this step's new pairs, ordered by body ids for a stable output
  std::vector<std::pair<int, int>> fresh;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    if (contact.dist > 0.0) continue;  // inside the margin, not touching
    int b1 = m->geom_bodyid[contact.geom1];
    int b2 = m->geom_bodyid[contact.geom2];
    if (b1 == 0 || b2 == 0 || b1 == b2) continue;  // world/floor or same link
    if (b1 > b2) std::swap(b1, b2);
    const auto pair = std::make_pair(b1, b2);
    if (seen_.count(pair) != 0) continue;
    if (std::find(fresh.begin(), fresh.end(), pair) == fresh.end()) fresh.push_back(pair);
  }
  std::sort(fresh.begin(), fresh.end());

  // record each pair once, at its first touch
  for (const auto& pair : fresh) {
    seen_.insert(pair);
    events_.push_back(ContactEvent{time_s, BodyName(m, pair.first), BodyName(m, pair.second)});
  }
  return static_cast<int>(fresh.size());
}

}  // namespace odori
