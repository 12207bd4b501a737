passgrad_add_test(common_tests
  SOURCES sexp_reader_test.cpp geometry_test.cpp params_test.cpp field_test.cpp profile_names_test.cpp
  LIBS common)
