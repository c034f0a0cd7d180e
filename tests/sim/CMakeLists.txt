odori_add_test(sim_test
  SOURCES servo_test.cc stop_rule_test.cc contact_monitor_test.cc replay_test.cc replay_hrp2_test.cc
  LIBS odori::sim
  LABELS sim)
# the raw retargeted salsa clip (needs odori::motion and ../shared/mocap)
odori_add_test(sim_salsa_test
  SOURCES replay_salsa_test.cc
  LIBS odori::sim odori::motion
  LABELS sim)
