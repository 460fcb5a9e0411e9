# Tests of the simulate layer (MuJoCo): the dynamics oracle (mj_inverse against rnea on every
# model of models/), the MJCF scenes, `sipline simulate`. Label simulate: the sanitizer run may
# leave it out with -LE simulate.
sipline_add_test(NAME simulate_test
  SOURCES oracle_test.cpp
  LIBS sipline::simulate
  LABELS simulate)
target_compile_definitions(simulate_test PRIVATE
  SIPLINE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  SIPLINE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
