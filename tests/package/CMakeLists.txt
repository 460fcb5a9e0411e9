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

# A consumer of the dynamics component alone: builds, runs, sees no other component nor Ceres.
add_test(NAME package.dynamics_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/dynamics_consumer ${CMAKE_CURRENT_BINARY_DIR}/dynamics_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command dynamics_consumer)
set_tests_properties(package.dynamics_consumer PROPERTIES FIXTURES_REQUIRED sipline_installed LABELS package)

# A consumer of the sip component: plans and certifies a tiny problem through the public API.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/sip_consumer_work)
add_test(NAME package.sip_consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${CMAKE_CURRENT_SOURCE_DIR}/sip_consumer ${CMAKE_CURRENT_BINARY_DIR}/sip_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command sip_consumer ${CMAKE_CURRENT_BINARY_DIR}/sip_consumer_work)
set_tests_properties(package.sip_consumer PROPERTIES FIXTURES_REQUIRED sipline_installed LABELS package
  TIMEOUT 600)

# A consumer of the simulate component (built with MuJoCo): brings sip and MuJoCo along.
if(TARGET sipline_simulate)
  add_test(NAME package.simulate_consumer
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
      ${CMAKE_CURRENT_SOURCE_DIR}/simulate_consumer ${CMAKE_CURRENT_BINARY_DIR}/simulate_consumer
      --build-generator ${CMAKE_GENERATOR}
      --build-options -DCMAKE_PREFIX_PATH=${_prefix} -DCMAKE_BUILD_TYPE=Release
      --test-command simulate_consumer)
  set_tests_properties(package.simulate_consumer PROPERTIES FIXTURES_REQUIRED sipline_installed
    LABELS package)
endif()

# The installed command, moved to another folder, plans, plots and views (no source-tree path).
add_test(NAME package.relocated_cli
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/relocated
          -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/relocated_cli.cmake)
set_tests_properties(package.relocated_cli PROPERTIES FIXTURES_REQUIRED sipline_installed
  LABELS package TIMEOUT 600)
