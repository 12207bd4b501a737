# Stand-ins for the server and the player, so the game runner and the series run end to end in tests.
add_executable(experiment_fake_server fake_server.cpp)
add_executable(experiment_fake_player fake_player.cpp)
set_target_properties(experiment_fake_server experiment_fake_player PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

passgrad_add_test(experiment_test
  SOURCES statistics_test.cpp results_test.cpp final_score_test.cpp episode_log_test.cpp
          command_line_test.cpp figures_test.cpp series_test.cpp play_end_to_end_test.cpp
          policy_behaviour_test.cpp choice_rewards_test.cpp ablation_test.cpp replay_page_test.cpp
          series_repeat_test.cpp table1_series_test.cpp policy_map_test.cpp seeds_report_test.cpp
          reward_option_test.cpp server_era_test.cpp option_checks_test.cpp program_check_test.cpp
  LIBS experiment ZLIB::ZLIB)
add_dependencies(experiment_test experiment_fake_server experiment_fake_player)
target_compile_definitions(experiment_test PRIVATE
  EXPERIMENT_FAKE_SERVER="$<TARGET_FILE:experiment_fake_server>"
  EXPERIMENT_FAKE_PLAYER="$<TARGET_FILE:experiment_fake_player>"
  EXPERIMENT_BINARY="$<TARGET_FILE:experiment_main>"
  PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# experiment submit against stand-in sbatch and squeue programs (slurm_stand_ins/), no daemons.
passgrad_add_test(experiment_slurm_test
  SOURCES slurm_submit_test.cpp slurm_seeds_test.cpp slurm_policies_test.cpp
  LIBS experiment)
add_dependencies(experiment_slurm_test experiment_fake_server experiment_fake_player experiment_main)
target_compile_definitions(experiment_slurm_test PRIVATE
  EXPERIMENT_FAKE_SERVER="$<TARGET_FILE:experiment_fake_server>"
  EXPERIMENT_FAKE_PLAYER="$<TARGET_FILE:experiment_fake_player>"
  EXPERIMENT_BINARY="$<TARGET_FILE:experiment_main>"
  SLURM_STAND_INS="${CMAKE_CURRENT_SOURCE_DIR}/slurm_stand_ins")
