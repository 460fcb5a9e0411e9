# sip tests: one GoogleTest executable (one file per header of sip/include/sipline/sip) and the
# command-line tests of `sipline` (cli_test.sh, one ctest per case). Test problems live in data/;
# their paths to the URDFs are relative to the problem file (../../../models).
find_package(nlohmann_json 3 REQUIRED)

sipline_add_test(NAME sip_test
  SOURCES problem_spec_test.cpp problem_test.cpp evaluate_test.cpp certify_test.cpp residuals_test.cpp
          plan_test.cpp io_test.cpp mimic_test.cpp collisions_test.cpp
          analytic_jacobian_test.cpp dense_kernels_test.cpp alm_test.cpp
          contacts_test.cpp free_base_test.cpp uncertain_test.cpp motion_test.cpp testing_test.cpp
  LIBS sipline::sip GTest::gmock nlohmann_json::nlohmann_json
  LABELS sip)
# The tests also check sip's private parts (residual blocks, row expressions): sip/src.
target_include_directories(sip_test PRIVATE "${PROJECT_SOURCE_DIR}/sip/src")
# Options are set by designated initialisers ({.threads = 2}) that leave the other optional
# fields unset on purpose; GCC 12 warns about each of them.
target_compile_options(sip_test PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(sip_test PRIVATE
  SIPLINE_SIP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SIPLINE_SIP_TEST_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  SIPLINE_SIP_TEST_MODELS="${PROJECT_SOURCE_DIR}/models"
  SIPLINE_SIP_TEST_DOCS="${PROJECT_SOURCE_DIR}/docs")
# The dense kernels once more, compiled for the baseline x86-64 only (sip_test runs the copy the
# CPU chooses): dense_kernels_test.cpp.
sipline_add_test(NAME dense_kernels_baseline_test
  SOURCES dense_kernels_test.cpp "${PROJECT_SOURCE_DIR}/sip/src/solve/dense_kernels.cpp"
  LABELS sip)
target_include_directories(dense_kernels_baseline_test PRIVATE "${PROJECT_SOURCE_DIR}/sip/src")
target_compile_definitions(dense_kernels_baseline_test PRIVATE SIPLINE_NO_TARGET_CLONES)

# Command-line tests: exit codes and messages of `sipline` (cli_test.sh CASE SIPLINE DATA ROOT).
# plan_swing plans the planar swing once (fixture sip_swing); the certify/tamper cases use it.
set(_sip_cli_root "${CMAKE_CURRENT_BINARY_DIR}/cli")
foreach(case help unknown_key wrong_type nan_value missing_urdf malformed_urdf unknown_root unknown_joint
             unknown_frame bad_options missing_solution malformed_solution plan_swing certify_solution
             tampered_solution solution_wrong_size problem_changed infeasible evaluate_methods
             evaluate_coarse_grid contact_unreachable plan_grid plan_start output_folder option_ranges no_rows certificate_binding inspect
             check_rederives point_certificate nonfinite_rows plot_no_shell view_checks view_meshes interrupted_plan
             unknown_geometry_link certify_motion certify_motion_bad_input plan_from_motion
             geometry_overflow resource_limits message_places one_sided urdf_overflow ceres_quiet
             option_sources)
  add_test(NAME sip.cli.${case}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" ${case} $<TARGET_FILE:sipline>
            "${CMAKE_CURRENT_SOURCE_DIR}/data" "${_sip_cli_root}")
  set_tests_properties(sip.cli.${case} PROPERTIES LABELS sip TIMEOUT 300)
endforeach()
set_tests_properties(sip.cli.plan_swing PROPERTIES FIXTURES_SETUP sip_swing)
# The kick end to end: Release only (scripts/test.sh leaves label e2e out of the sanitizer run).
foreach(case plan_kick plan_kick_jacobians plan_kick_paper plan_kick_fast plan_kick_infeasible plan_reach_around plan_kick_selfcollide
             plan_kick_payload plan_kick_payload_box plan_squat plan_step plan_lean_reach
             plan_lean_unrefined plan_g1_squat plan_arm7_continuation plan_free_base_squat)
  add_test(NAME sip.cli.${case}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" ${case} $<TARGET_FILE:sipline>
            "${CMAKE_CURRENT_SOURCE_DIR}/data" "${_sip_cli_root}")
  set_tests_properties(sip.cli.${case} PROPERTIES LABELS "sip;e2e" TIMEOUT 900)
endforeach()
set_tests_properties(sip.cli.certify_solution sip.cli.plan_start sip.cli.tampered_solution sip.cli.solution_wrong_size
                     sip.cli.problem_changed sip.cli.output_folder sip.cli.option_ranges sip.cli.option_sources sip.cli.certificate_binding
                     sip.cli.check_rederives sip.cli.nonfinite_rows sip.cli.certify_motion sip.cli.plan_from_motion sip.cli.plot_no_shell sip.cli.interrupted_plan sip.cli.view_checks
                     PROPERTIES FIXTURES_REQUIRED sip_swing)
