# odori::text: UTF-8 checks and terminal escaping for every input boundary
# (no dependencies, so the config layer links it without the stages).
add_library(odori_text text_encoding.cc)
add_library(odori::text ALIAS odori_text)
target_include_directories(odori_text PUBLIC ${ODORI_SOURCE_ROOT}/src)
target_link_libraries(odori_text PRIVATE odori_warnings)

# odori::motion: BVH parsing, skeleton dialects, geometric IK to HRP-2 joints,
# resampling to 200 Hz, CSV joint-angle I/O, the built-in demo dance.
add_library(odori_motion
  angle_continuity.cc
  arm_ik.cc
  bvh.cc
  bvh_kinematics.cc
  demo_dance.cc
  resample.cc
  retarget.cc
  skeleton_dialect.cc
  trajectory_csv.cc)
add_library(odori::motion ALIAS odori_motion)
target_include_directories(odori_motion PUBLIC ${ODORI_SOURCE_ROOT}/src ${ODORI_SOURCE_ROOT})
target_link_libraries(odori_motion
  PUBLIC Eigen3::Eigen yaml-cpp odori::robot odori::text
  PRIVATE odori_warnings)
