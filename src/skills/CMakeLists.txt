add_library(skills
  kick_planner.cpp
  movement.cpp
  ball_skills.cpp
  goalie_and_look.cpp
  uva_skills.cpp
  uva_move_to_pos.cpp
  uva_interception_point.cpp
)
target_include_directories(skills PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skills PUBLIC worldmodel PRIVATE passgrad_warnings)
