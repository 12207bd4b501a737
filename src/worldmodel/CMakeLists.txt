add_library(worldmodel
  sensor_parser.cpp
  see_parser.cpp
  see_scanner.cpp
  body_parser.cpp
  body_scanner.cpp
  hear_parser.cpp
  command.cpp
  localisation.cpp
  intercept.cpp
  world_model.cpp
  world_update.cpp
  world_see.cpp
  player_tracking.cpp
)
target_include_directories(worldmodel PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(worldmodel PUBLIC common PRIVATE passgrad_warnings)
