# The replay viewer (src/viewer, JavaScript): node:test unit tests, and end-to-end tests in Debian's
# headless chromium driven by puppeteer-core (node_modules from `npm ci`, run by scripts/setup.sh).
find_program(PASSGRAD_NODE node)
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(name reader decisions controls page browser)
  if(PASSGRAD_NODE)
    add_test(NAME viewer_${name} COMMAND ${PASSGRAD_NODE} --test ${viewer_dir}/${name}.test.mjs
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME viewer_${name} COMMAND ${CMAKE_COMMAND} -E echo "node is not installed (scripts/setup.sh installs it)")
    set_tests_properties(viewer_${name} PROPERTIES WILL_FAIL TRUE)
  endif()
  set_tests_properties(viewer_${name} PROPERTIES LABELS viewer TIMEOUT 240)
endforeach()
