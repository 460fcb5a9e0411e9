# Package tests: install sipline into a prefix under the build tree, then configure and build
# consumer projects against it with find_package(sipline COMPONENTS ...).
set(_prefix ${CMAKE_BINARY_DIR}/package-prefix)
add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_prefix})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP sipline_installed LABELS package)

# A consumer of the taylor component alone: builds, runs, and must not see other components.
add_test(NAME package.taylor_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/taylor_consumer ${CMAKE_CURRENT_BINARY_DIR}/taylor_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command taylor_consumer)
set_tests_properties(package.taylor_consumer PROPERTIES FIXTURES_REQUIRED sipline_installed LABELS package)

# An unknown component must fail configuration with a message naming it.
add_test(NAME package.unknown_component
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/unknown_component
    -B ${CMAKE_CURRENT_BINARY_DIR}/unknown_component -DCMAKE_PREFIX_PATH=${_prefix})
set_tests_properties(package.unknown_component PROPERTIES FIXTURES_REQUIRED sipline_installed
  LABELS package WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "unknown component 'warpdrive'")

# A consumer of the bspline component: brings taylor along, and nothing else.
add_test(NAME package.bspline_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/bspline_consumer ${CMAKE_CURRENT_BINARY_DIR}/bspline_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command bspline_consumer)
set_tests_properties(package.bspline_consumer PROPERTIES FIXTURES_REQUIRED sipline_installed LABELS package)
