add_library(formations
  role.cpp
  formation_parser.cpp
  strategic_position.cpp
)
target_include_directories(formations PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(formations PUBLIC common PRIVATE passgrad_warnings)
