if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()

passgrad_add_test(server_log_test
  SOURCES rcg_test.cpp log_names_test.cpp log_output_test.cpp
  LIBS server_log ZLIB::ZLIB)

passgrad_add_test(server_sensors_test
  SOURCES message_buffer_test.cpp see_samples_test.cpp visual_sensor_test.cpp player_serializer_test.cpp
          coach_visual_test.cpp freeform_limits_test.cpp
  LIBS server_sensors)

if(TARGET server_app)
  passgrad_add_test(server_protocol_test
    SOURCES protocol_test.cpp session_replay_test.cpp sense_body_angle_test.cpp coach_test.cpp repeated_init_test.cpp
            old_protocols_test.cpp probe_fixture_test.cpp coach_rules_test.cpp
    LIBS server_app)
endif()
if(TARGET server_app)
  passgrad_add_test(server_see_phase_test
    SOURCES see_phase_test.cpp
    LIBS server_app)
endif()
if(TARGET server_app)
  passgrad_add_test(server_command_order_test
    SOURCES command_order_test.cpp
    LIBS server_app)
endif()
if(TARGET server_app)
  passgrad_add_test(server_game_test SERIAL
    SOURCES game_test.cpp
    LIBS server_app)
endif()
if(TARGET soccer_server)
  passgrad_add_test(server_cli_test
    SOURCES cli_test.cpp
    LIBS server_app)
  add_dependencies(server_cli_test soccer_server)
  target_compile_definitions(server_cli_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
