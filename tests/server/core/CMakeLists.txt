passgrad_add_test(server_core_tests
  SOURCES
    physics_fixture.cpp
    physics_replay_test.cpp
    physics_formula_test.cpp
    command_parser_test.cpp
    command_execution_test.cpp
    connection_test.cpp
    player_types_test.cpp
    referee_rules_test.cpp
    referee_sequence_test.cpp
    determinism_test.cpp
    full_game_test.cpp
    noise_test.cpp
    robustness_test.cpp
    session_replay_test.cpp
    trainer_commands_test.cpp
  LIBS server_core)
