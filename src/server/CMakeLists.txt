# The rcssserver-19-compatible simulator. core/ (owned by server-core) is the simulation; the rest is
# I/O around it: sensors (message texts), log (.rcg/.rcl), net (UDP), app (timing, CLI, main).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()

add_library(server_sensors
  sensors/visual_sensor.cpp
  sensors/body_sensor.cpp
  sensors/aural_sensor.cpp
  sensors/coach_visual.cpp
  sensors/coach_serializer.cpp
  sensors/player_serializer.cpp
)
target_include_directories(server_sensors PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(server_sensors PUBLIC common PRIVATE passgrad_warnings)

add_library(server_log
  log/show_frame.cpp
  log/log_names.cpp
  log/rcg_writer.cpp
  log/rcg_reader.cpp
  log/rcl_writer.cpp
  log/log_output.cpp
  log/igzip_writer.cpp
)
target_link_libraries(server_log PUBLIC server_sensors common PRIVATE ZLIB::ZLIB ISAL::isal passgrad_warnings)

add_library(server_net net/udp_socket.cpp net/datagram_poller.cpp net/udp_client.cpp net/scripted_players.cpp)
target_link_libraries(server_net PUBLIC Boost::boost Threads::Threads common PRIVATE passgrad_warnings)
target_compile_definitions(server_net PUBLIC BOOST_ASIO_NO_DEPRECATED)
# asio's inlined scheduler code trips -Wnull-dereference at -O2 (a known false positive).
target_compile_options(server_net PUBLIC -Wno-null-dereference)

# The server process needs the simulation core (server-core's target).
if(TARGET server_core)
  add_library(server_app
    app/command_order.cpp
    app/options.cpp
    app/server_app.cpp
    app/server_clients.cpp
    app/online_coaches.cpp
  )
  target_link_libraries(server_app PUBLIC server_core server_net server_log server_sensors common
                                   PRIVATE passgrad_warnings)
  add_executable(soccer_server app/main.cpp)
  target_link_libraries(soccer_server PRIVATE server_app passgrad_warnings)
  set_target_properties(soccer_server PROPERTIES PASSGRAD_LTO_PROGRAM ON)  # link-time optimised (CMakeLists.txt)
endif()
