# Fit speed (issue 4): the CMU salsa clips and a 60 s loop of the lead clip,
# velocity 0.8 and torque 1.0 on all arm joints, solver alm against thesis.
if(TARGET odori_fit AND TARGET odori_motion)
  odori_add_bench(fit_bench ${CMAKE_CURRENT_SOURCE_DIR}/fit_bench.cc odori::fit odori::motion odori::robot)
endif()
# The self-collision limit's cost (issue 13): collision margin 1 cm against
# off at every default limit, salsa windows.
if(TARGET odori_fit AND TARGET odori_motion)
  odori_add_bench(collision_bench ${CMAKE_CURRENT_SOURCE_DIR}/collision_bench.cc odori::fit odori::motion odori::robot)
endif()
# Solver against solver (issue 14): alm and ipopt on the salsa clips, the
# 30 s and 60 s loops and a level-2 refinement window.
if(TARGET odori_fit AND TARGET odori_motion)
  odori_add_bench(solver_bench ${CMAKE_CURRENT_SOURCE_DIR}/solver_bench.cc odori::fit odori::motion odori::robot)
endif()
