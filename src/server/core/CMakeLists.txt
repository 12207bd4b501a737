# server_core: the simulation model of our rcssserver-compatible server (no I/O; see CONTRACT.md).
add_library(server_core
  simulation.cpp
  connection.cpp
  step.cpp
  physics.cpp
  player_types.cpp
  command_lexer.cpp
  command_parser.cpp
  command_executor.cpp
  trainer_commands.cpp
  coach_commands.cpp
  referee/field_areas.cpp
  referee/referees.cpp
  referee/time_rule.cpp
  referee/ball_stuck_rule.cpp
  referee/kick_off_position_rule.cpp
  referee/offside_rule.cpp
  referee/free_kick_rule.cpp
  referee/touch_rule.cpp
  referee/catch_rule.cpp
  referee/foul_rule.cpp
  referee/penalty_rule.cpp
)
target_include_directories(server_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(server_core PUBLIC common PRIVATE passgrad_warnings)
