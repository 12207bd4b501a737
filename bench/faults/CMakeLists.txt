# Fault benchmarks: the UDP chaos relay and the figures of a game played under faults.
add_executable(udp_chaos udp_chaos.cpp)
target_link_libraries(udp_chaos PRIVATE passgrad_warnings)
if(TARGET server_log AND TARGET learning)
  add_executable(fault_stats fault_stats.cpp)
  target_link_libraries(fault_stats PRIVATE server_log learning passgrad_warnings)
endif()
