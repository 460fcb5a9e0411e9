# Tests of the simulate layer (MuJoCo): the dynamics oracle (mj_inverse against rnea on every
# model of models/), the scenes of the examples, `sipline simulate` on a planned motion and its
# bad input. Label simulate: the sanitizer run may leave it out with -LE simulate.
find_package(nlohmann_json 3 REQUIRED)
sipline_add_test(NAME simulate_test
  SOURCES free_joint_test.cpp oracle_test.cpp simulate_test.cpp
  LIBS sipline::simulate nlohmann_json::nlohmann_json
  LABELS simulate)
target_compile_definitions(simulate_test PRIVATE
  SIPLINE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  SIPLINE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  SIPLINE_SIP_DATA="${PROJECT_SOURCE_DIR}/tests/sip/data"
  SIPLINE_CLI="$<TARGET_FILE:sipline>")
add_dependencies(simulate_test sipline)
# `sipline view` overlays a simulation: tested where the page is bundled.
if(TARGET sipline_viewer)
  target_compile_definitions(simulate_test PRIVATE SIPLINE_HAS_VIEWER=1)
  add_dependencies(simulate_test sipline_viewer)
endif()

# The certified kick planned and simulated from the command line: the issue's targets (stand,
# slip <= 1 mm, tracking <= 1e-2 rad). Labels simulate and e2e.
add_test(NAME simulate.kick_e2e
  COMMAND ${CMAKE_COMMAND} -DSIPLINE=$<TARGET_FILE:sipline> -DPROBLEM=${PROJECT_SOURCE_DIR}/examples/kick.yaml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/kick_e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/kick_e2e.cmake)
set_tests_properties(simulate.kick_e2e PROPERTIES LABELS "simulate;e2e" TIMEOUT 300)

# The double-support squat on a free base (tests/sip/data/free_base_squat.yaml; a plan of about
# 40 s): its six base coordinates are MuJoCo's free joint; the same targets as the kick's.
add_test(NAME simulate.free_base_squat_e2e
  COMMAND ${CMAKE_COMMAND} -DSIPLINE=$<TARGET_FILE:sipline>
          -DPROBLEM=${PROJECT_SOURCE_DIR}/tests/sip/data/free_base_squat.yaml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/free_base_squat_e2e -DNAME=free_base_squat -DMIN_STEPS=1000
          -P ${CMAKE_CURRENT_SOURCE_DIR}/kick_e2e.cmake)
set_tests_properties(simulate.free_base_squat_e2e PROPERTIES LABELS "simulate;e2e" TIMEOUT 900)
# The step with a landing MuJoCo's soft contacts follow (tests/simulate/data/step_landing.yaml:
# knots after touch-down and the swing foot's touch-down rows; a plan of about a minute): the
# same targets, on every sole of both windows.
add_test(NAME simulate.step_landing_e2e
  COMMAND ${CMAKE_COMMAND} -DSIPLINE=$<TARGET_FILE:sipline>
          -DPROBLEM=${CMAKE_CURRENT_SOURCE_DIR}/data/step_landing.yaml
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/step_landing_e2e -DNAME=step_landing -DMIN_STEPS=3000
          -P ${CMAKE_CURRENT_SOURCE_DIR}/kick_e2e.cmake)
set_tests_properties(simulate.step_landing_e2e PROPERTIES LABELS "simulate;e2e" TIMEOUT 900)
