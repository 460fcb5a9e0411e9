# The examples of docs/api.md, compiled and run (label `docs`). Each file holds one example
# between `// [example-begin NAME]` and `// [example-end]`; docs_snippets checks that the code
# blocks of docs/api.md are the same text.
sipline_add_test(NAME docs_examples
  SOURCES taylor_example.cpp bspline_example.cpp dynamics_example.cpp sip_example.cpp
  LIBS sipline::sip
  LABELS docs)
target_compile_definitions(docs_examples PRIVATE SIPLINE_DOCS_MODELS="${PROJECT_SOURCE_DIR}/models")

# The README's example: a program of its own, run from the repository's root; it plans the whole
# kick (label e2e: Release only, scripts/test.sh leaves it out of the sanitizer run).
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE sipline::sip)
add_test(NAME docs_readme_example COMMAND readme_example WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_readme_example PROPERTIES LABELS "docs;e2e" TIMEOUT 900)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs_snippets
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_snippets.py
                   ${PROJECT_SOURCE_DIR}/docs/api.md ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(docs_snippets PROPERTIES LABELS docs)
endif()
