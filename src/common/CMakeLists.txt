add_library(common
  sexp/sexp_reader.cpp
  params/param_table.cpp
  params/param_io.cpp
  params/server_param.cpp
  params/player_param.cpp
  params/player_type.cpp
  params/profile_names.cpp
  field/landmarks.cpp
  protocol/play_mode.cpp
)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(common PUBLIC Eigen3::Eigen PRIVATE passgrad_warnings)
