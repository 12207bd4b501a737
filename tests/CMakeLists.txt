# One test executable per module; each module's folder registers its own tests with ctest.
set(PASSGRAD_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# passgrad_add_test(NAME [SERIAL] SOURCES... LIBS lib... [LABELS label...]) builds a GoogleTest binary
# and registers its cases. SERIAL: the cases run alone (ctest RUN_SERIAL), for tests that play in real
# time or measure timing, which another test on the same two cores would disturb.
function(passgrad_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main passgrad_warnings)
  target_compile_definitions(${name} PRIVATE PASSGRAD_TEST_DATA_DIR="${PASSGRAD_TEST_DATA_DIR}"
                                             PASSGRAD_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(serial FALSE)
  if(ARG_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "${ARG_LABELS}" RUN_SERIAL ${serial})
endfunction()

foreach(module IN LISTS PASSGRAD_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
  add_subdirectory(integration)
endif()
add_subdirectory(viewer)
add_subdirectory(docs)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reference/CMakeLists.txt)
  add_subdirectory(reference)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/faults/CMakeLists.txt)
  add_subdirectory(faults)
endif()
