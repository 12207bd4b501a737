# Team benchmarks and game tools.
if(TARGET server_log)
  add_executable(game_stats game_stats.cpp)
  target_link_libraries(game_stats PRIVATE rcg_touches server_log passgrad_warnings)
endif()
