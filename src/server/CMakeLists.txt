# The rcssserver-19-compatible simulator. core/ (owned by server-core) is the simulation; the rest is
# I/O around it: sensors (message texts), log (.rcg/.rcl), net (UDP), app (timing, CLI, main).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()

add_library(server_sensors
  sensors/visual_sensor.cpp
  sensors/body_sensor.cpp
  sensors/aural_sensor.cpp
)
target_include_directories(server_sensors PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(server_sensors PUBLIC common PRIVATE passgrad_warnings)

add_library(server_log
  log/show_frame.cpp
  log/log_names.cpp
  log/rcg_writer.cpp
  log/rcg_reader.cpp
  log/rcl_writer.cpp
)
target_link_libraries(server_log PUBLIC server_sensors common PRIVATE passgrad_warnings)
