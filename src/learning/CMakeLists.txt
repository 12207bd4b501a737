# Pass-selection learning of the midfielders (docs/method.md). Sees the world only through
# learning/world_view.h; depends on common (geometry, play modes) and nothing else.
add_library(learning
  heuristics.cpp
  boltzmann_policy.cpp
  possession_tracker.cpp
  reward_baseline.cpp
  reinforce_learner.cpp
  reward_registry.cpp
  inverse_length_reward.cpp
  remaining_length_reward.cpp
  territory_reward.cpp
  goal_reward.cpp
  weights_store.cpp
  episode_log.cpp
  decision_log.cpp
  learning_options.cpp
  pass_learning_agent.cpp
)
target_link_libraries(learning PUBLIC common PRIVATE passgrad_warnings)
