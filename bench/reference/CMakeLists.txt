# The reference comparison (issue 21): figures of full games from their game logs, over games, and
# side by side for two pairings. play_games.sh plays the games.
if(TARGET server_log AND TARGET learning AND TARGET rcg_touches)
  add_library(truth_possession truth_possession.cpp)
  target_include_directories(truth_possession PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(truth_possession PUBLIC learning common PRIVATE passgrad_warnings)

  add_library(reference_figures reference_figures.cpp over_games.cpp)
  target_include_directories(reference_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(reference_figures PUBLIC truth_possession rcg_touches server_log Boost::boost
                        PRIVATE passgrad_warnings)

  add_executable(reference_stats reference_stats.cpp)
  target_link_libraries(reference_stats PRIVATE reference_figures passgrad_warnings)
endif()
