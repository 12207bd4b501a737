passgrad_add_test(worldmodel_tests
  SOURCES
    sensor_parser_test.cpp
    sensor_scanner_test.cpp
    localisation_test.cpp
    prediction_test.cpp
    world_model_test.cpp
    command_test.cpp
    ghost_removal_test.cpp
  LIBS worldmodel)
