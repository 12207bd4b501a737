# The project's Markdown pages (README.md, docs/, the components' READMEs): every relative link
# resolves (tests/docs/doc_links.mjs; `node tests/docs/doc_links.mjs` lists the broken ones).
find_program(PASSGRAD_NODE node)
if(PASSGRAD_NODE)
  add_test(NAME docs_links COMMAND ${PASSGRAD_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/links.test.mjs
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME docs_links COMMAND ${CMAKE_COMMAND} -E echo "node is not installed (scripts/setup.sh installs it)")
  set_tests_properties(docs_links PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(docs_links PROPERTIES LABELS docs TIMEOUT 60)
