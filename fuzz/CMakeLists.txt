# libFuzzer targets (clang only): configure with -DCMAKE_CXX_COMPILER=clang++ -DPASSGRAD_FUZZ=ON,
# or just run scripts/fuzz.sh.
function(passgrad_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

passgrad_add_fuzzer(sexp_fuzz sexp_fuzz.cpp common)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server_command_fuzz.cpp AND TARGET server_core)
  passgrad_add_fuzzer(server_command_fuzz server_command_fuzz.cpp server_core)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sensor_scanner_fuzz.cpp AND TARGET worldmodel)
  passgrad_add_fuzzer(sensor_scanner_fuzz sensor_scanner_fuzz.cpp worldmodel)
endif()
