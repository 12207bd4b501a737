passgrad_add_test(learning_tests
  SOURCES
    heuristics_test.cpp
    boltzmann_policy_test.cpp
    reinforce_learner_test.cpp
    reward_baseline_test.cpp
    possession_tracker_test.cpp
    weights_store_test.cpp
    episode_log_test.cpp
    learning_options_test.cpp
    pass_learning_agent_test.cpp
    reward_rules_test.cpp
    reward_variants_agent_test.cpp
  LIBS learning)
# The shipped defaults are part of the product, so one test checks that conf/learning.conf parses to them.
target_compile_definitions(learning_tests PRIVATE PASSGRAD_LEARNING_CONF="${PROJECT_SOURCE_DIR}/conf/learning.conf")
