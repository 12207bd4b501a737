# Decision, timing and options tests need only agent_core (hand-built situations, no world model).
if(TARGET agent_core AND TARGET learning)
  passgrad_add_test(agent_test
    SOURCES player_options_test.cpp profile_options_test.cpp action_timing_test.cpp decision_test.cpp
            set_play_test.cpp base_team_decision_test.cpp demeer5_decision_test.cpp
    LIBS agent_core)
  target_compile_definitions(agent_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# scripts/start_team.sh with a stand-in player program.
passgrad_add_test(start_team_test SOURCES start_team_test.cpp)
target_compile_definitions(start_team_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The UDP client against a scripted loopback server.
if(TARGET agent)
  passgrad_add_test(agent_connection_test SOURCES server_connection_test.cpp LIBS agent)
  # Boost.Asio's templates trip GCC's -Wnull-dereference (false positives inside the library).
  set_source_files_properties(server_connection_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
endif()

# The situation the decision reads, built from a fed world model.
if(TARGET agent)
  passgrad_add_test(agent_situation_test SOURCES situation_builder_test.cpp LIBS agent)
endif()

# The sense-think-act loop against a scripted server replaying real-server datagrams.
if(TARGET player)
  passgrad_add_test(agent_loop_test SOURCES player_loop_test.cpp LIBS agent)
  target_compile_definitions(agent_loop_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_source_files_properties(player_loop_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
endif()

# One short game against our own server (label "integration"; about 10-30 s).
if(TARGET player AND TARGET soccer_server)
  # The process helpers (spawn, wait, free ports) are the fault tests' (tests/faults/fault_support).
  passgrad_add_test(agent_game_test SERIAL SOURCES game_integration_test.cpp ../faults/fault_support.cpp
                    LABELS integration)
  target_compile_definitions(agent_game_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(agent_game_test player soccer_server)
endif()
