# The experiments of the paper's Section V: games, learning and evaluation series, Table 1, figures.
add_library(experiment
  stats/win_statistics.cpp
  results/game_record.cpp
  results/results_file.cpp
  logs/final_score.cpp
  logs/episode_log.cpp
  logs/decision_log.cpp
  run/child_process.cpp
  run/interrupt.cpp
  run/port_allocator.cpp
  run/connection_watch.cpp
  run/game_runner.cpp
  run/game_slots.cpp
  util/files.cpp
  results/merge.cpp
  series/progress.cpp
  series/series_settings.cpp
  series/profile_file.cpp
  series/server_era.cpp
  series/replay_page.cpp
  series/learning_series.cpp
  series/evaluation_series.cpp
  series/line_log.cpp
  series/table1_series.cpp
  report/table1.cpp
  report/policy_behaviour.cpp
  report/choice_rewards.cpp
  report/figures.cpp
  report/replay_links.cpp
  report/run_report.cpp
  ablation/ablation_variants.cpp
  ablation/ablation_run.cpp
  ablation/ablation_report.cpp
  policies/policy_set.cpp
  policies/policy_map.cpp
  policies/policy_map_report.cpp
  seeds/seeds_report.cpp
  cli/command_line.cpp
  cli/command_usage.cpp
  cli/option_checks.cpp
  cli/common_options.cpp
  cli/game_command_parsers.cpp
  cli/table1_command_parsers.cpp
  cli/policies_command_parser.cpp
  cli/submit_command_parser.cpp
  cli/table1_plan.cpp
  cli/policies_plan.cpp
  cli/run_commands.cpp
  cluster/evaluation_tasks.cpp
  cluster/workflow.cpp
  cluster/table1_workflow.cpp
  cluster/seeds_workflow.cpp
  cluster/policies_workflow.cpp
  cluster/program_output.cpp
  cluster/slurm_submit.cpp
)
target_include_directories(experiment PUBLIC ${PROJECT_SOURCE_DIR}/src)
# learning: the reward rules' names and the weights file format (policies writes weights files).
target_link_libraries(experiment PUBLIC common learning Threads::Threads Boost::program_options PRIVATE ZLIB::ZLIB passgrad_warnings)

# The executable has the library's name too; its file is build/bin/experiment.
add_executable(experiment_main main.cpp)
set_target_properties(experiment_main PROPERTIES OUTPUT_NAME experiment)
target_link_libraries(experiment_main PRIVATE experiment passgrad_warnings)
