# Faults (issue 12): a vanished server, hostile clients, killed runs, the UDP chaos relay. Each case
# plays short real games (label "integration"), alone on the machine (SERIAL: some measure timing).
# udp_chaos is defined later (bench/ comes after tests/); a dependency may name it before.
if(TARGET player AND TARGET soccer_server AND TARGET learning AND TARGET experiment_main)
  passgrad_add_test(faults_test SERIAL
    SOURCES fault_support.cpp vanished_server_test.cpp hostile_clients_test.cpp experiment_faults_test.cpp udp_chaos_test.cpp
    LIBS learning
    LABELS integration)
  target_compile_definitions(faults_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(faults_test player soccer_server experiment_main udp_chaos)
endif()
