// Ghost of the commanded pose: the robot's moving geoms at the commanded
// joint angles, added to a scene as translucent green copies where they
// depart from the simulated robot.
#pragma once

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;
struct mjvOption_;
typedef struct mjvOption_ mjvOption;
struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace odori {

inline constexpr float kGhostRgba[4] = {0.1f, 0.9f, 0.3f,
                                        0.3f};  // translucent green (the robot is white, silver, blue)
// A ghost geom whose every point is within this distance of the same geom of
// the simulated robot is not drawn: it would only tint the robot. About half
// a pixel at 640x480 from the stage cameras (2.4 m, fovy 45 deg: 4 mm/px). [m]
inline constexpr double kGhostHideDistanceM = 0.002;

// Adds the geoms of all bodies but the world (mjCAT_DYNAMIC) of `ghost` to
// `scene`, coloured kGhostRgba and marked transparent, except those that
// coincide with `actual` to within kGhostHideDistanceM (bound: centre shift
// + bounding radius * largest rotation-matrix change). @pre mj_kinematics has
// run on both. Returns the number of geoms added (fewer when the scene is full).
int AddGhostGeoms(const mjModel* m, const mjData* actual, mjData* ghost, const mjvOption* option,
                  mjvScene* scene);

}  // namespace odori
