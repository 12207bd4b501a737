passgrad_add_test(skills_tests
  SOURCES
    kick_planner_test.cpp
    skills_test.cpp
    pass_kick_test.cpp
    uva_skills_test.cpp
    uva_interception_point_test.cpp
  LIBS skills)
