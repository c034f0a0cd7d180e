// ContactMonitor: reports link-against-link contacts of the robot during a
// replay (arms against torso, head and each other), one event per body pair at
// its first touch.
#pragma once

#include <set>
#include <utility>
#include <vector>

#include "sim/replay.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace odori {

class ContactMonitor {
 public:
  // Scans d->contact (as computed by the last mj_forward / mj_step of `d`)
  // for contacts with distance <= 0 between geoms of two different bodies,
  // neither of them the world body (id 0: floor, scene). A body pair seen for
  // the first time is recorded with `time_s` [s], the bodies' names (the
  // lower body id first) and the geoms of its deepest contact in `d` (name,
  // else "geom<id>"). Returns the number of new pairs: they are the last
  // entries of events().
  int Scan(const mjModel* m, const mjData* d, double time_s);

  // New pairs in order of first touch (ties in body-id order).
  const std::vector<ContactEvent>& events() const { return events_; }

 private:
  std::set<std::pair<int, int>> seen_;
  std::vector<ContactEvent> events_;
};

}  // namespace odori
