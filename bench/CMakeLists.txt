# Benchmarks: programs that print figures (never timed unit tests).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server/CMakeLists.txt)
  add_subdirectory(server)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/team/CMakeLists.txt)
  add_subdirectory(team)
endif()
