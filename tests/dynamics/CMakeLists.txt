# Unit tests of the dynamics layer. Ceres is used only for ceres/jet.h in jet_test.cpp; the
# Taylor-model scalars are tested in a separate executable linked with sipline::taylor.
find_package(Ceres REQUIRED)

set(_dyn_test_defs
  SIPLINE_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../models"
  SIPLINE_DYNAMICS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

sipline_add_test(NAME dynamics_test
  SOURCES model_test.cpp kinematics_test.cpp rnea_test.cpp jet_test.cpp contact_test.cpp
    tree_test.cpp passes_test.cpp mimic_test.cpp rnea_derivatives_test.cpp frames_test.cpp
    collision_test.cpp appearance_test.cpp
    external_wrench_test.cpp free_base_test.cpp
  LIBS sipline::dynamics Ceres::ceres
  LABELS dynamics)
target_compile_definitions(dynamics_test PRIVATE ${_dyn_test_defs})

if(TARGET sipline::taylor AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/taylor_scalar_test.cpp")
  sipline_add_test(NAME dynamics_taylor_test
    SOURCES taylor_scalar_test.cpp rnea_derivatives_taylor_test.cpp
      external_wrench_taylor_test.cpp
    LIBS sipline::dynamics sipline::taylor
    LABELS dynamics)
  target_compile_definitions(dynamics_taylor_test PRIVATE ${_dyn_test_defs})
endif()
