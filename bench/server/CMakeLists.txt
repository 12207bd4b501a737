if(TARGET server_app)
  add_executable(server_bench server_bench.cpp)
  target_link_libraries(server_bench PRIVATE server_app passgrad_warnings)
endif()
