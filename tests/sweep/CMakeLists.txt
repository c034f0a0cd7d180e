# odori sweep: the sweep file, its cells and their files (unit), the local
# backend on a tiny grid, and the Slurm backend on a real single-node
# cluster (slurmctld + slurmd + munged on localhost, started and stopped by
# the test's own script).
if(TARGET odori_experiment)
  odori_add_test(sweep_test SOURCES sweep_test.cc LIBS odori::experiment)
endif()

if(TARGET odori)
  add_test(NAME sweep.local
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local_sweep_test.sh $<TARGET_FILE:odori> ${CMAKE_BINARY_DIR}/test-runs/sweep_local
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(sweep.local PROPERTIES LABELS "sweep" TIMEOUT 600)

  add_test(NAME sweep.slurm_cluster
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_selftest.sh ${CMAKE_BINARY_DIR}/test-runs/slurm_selftest
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(sweep.slurm_cluster PROPERTIES LABELS "sweep;slurm" TIMEOUT 300 RESOURCE_LOCK slurm)

  add_test(NAME sweep.slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:odori> ${CMAKE_BINARY_DIR}/test-runs/sweep_slurm
    WORKING_DIRECTORY ${ODORI_SOURCE_ROOT})
  set_tests_properties(sweep.slurm PROPERTIES LABELS "sweep;slurm" TIMEOUT 600 RESOURCE_LOCK slurm)
endif()
