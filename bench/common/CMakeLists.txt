# Code shared by the game tools of bench/ (team, reference).
if(TARGET server_log)
  add_library(rcg_touches rcg_touches.cpp)
  target_include_directories(rcg_touches PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rcg_touches PUBLIC server_log PRIVATE passgrad_warnings)
endif()
