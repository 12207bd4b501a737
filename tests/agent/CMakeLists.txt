# Decision, timing and options tests need only agent_core (hand-built situations, no world model).
if(TARGET agent_core AND TARGET learning)
  passgrad_add_test(agent_test
    SOURCES player_options_test.cpp action_timing_test.cpp decision_test.cpp set_play_test.cpp
    LIBS agent_core)
  target_compile_definitions(agent_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
