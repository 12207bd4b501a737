# Live tests: one scenario player (a test-only client built on the agent's connection, the world model
# and the skills) against the project's soccer_server, placed through the trainer port; the truth is
# the trainer's see_global. They need the server and the player-side libraries.
if(TARGET agent AND TARGET skills AND TARGET worldmodel AND TARGET soccer_server AND TARGET server_net)
  add_executable(scenario_player scenario_player.cpp scenario_behaviours.cpp)
  target_link_libraries(scenario_player PRIVATE agent skills worldmodel passgrad_warnings)
  # GCC 12 reports -Wnull-dereference false positives inside libstdc++ streams and asio here.
  set_source_files_properties(scenario_player.cpp live_support.cpp live_scenario.cpp live_realtime_test.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

  passgrad_add_test(live_integration_test SERIAL
    SOURCES live_support.cpp live_scenario.cpp live_localisation_test.cpp live_ball_test.cpp live_realtime_test.cpp
            live_base_team_test.cpp
    LIBS worldmodel server_net common
    LABELS live)
  target_compile_definitions(live_integration_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(live_integration_test scenario_player soccer_server)
  if(TARGET player)
    add_dependencies(live_integration_test player)
  endif()
else()
  message(STATUS "integration: agent, skills, worldmodel or soccer_server missing; live tests skipped")
endif()
