passgrad_add_test(formations_test SOURCES formations_test.cpp strategic_position_test.cpp LIBS formations)
target_compile_definitions(formations_test PRIVATE PASSGRAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
