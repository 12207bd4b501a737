# The reference comparison's tools (bench/reference): figures from a recorded rcssserver 19 game,
# the offline possession episodes, the statistics; and (live) the offline episodes against a tracker
# fed live with the truth during a short game on our server.
passgrad_add_test(reference_figures_test SOURCES reference_figures_test.cpp LIBS reference_figures)

if(TARGET soccer_server AND TARGET player AND TARGET server_net AND TARGET worldmodel)
  passgrad_add_test(reference_live_test SERIAL
    SOURCES live_episodes_test.cpp ../integration/live_support.cpp
    LIBS reference_figures worldmodel server_net common
    LABELS live)
  target_compile_definitions(reference_live_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_source_files_properties(../integration/live_support.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
  add_dependencies(reference_live_test soccer_server player)
endif()
