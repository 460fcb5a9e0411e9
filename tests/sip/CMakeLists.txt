# sip tests: one GoogleTest executable (one file per header of sip/include/sipline/sip) and the
# command-line tests of `sipline` (cli_test.sh, one ctest per case). Test problems live in data/;
# their paths to the URDFs are relative to the problem file (../../../models).
sipline_add_test(NAME sip_test
  SOURCES problem_spec_test.cpp evaluate_test.cpp
  LIBS sipline::sip GTest::gmock
  LABELS sip)
target_compile_definitions(sip_test PRIVATE
  SIPLINE_SIP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SIPLINE_SIP_TEST_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  SIPLINE_SIP_TEST_MODELS="${PROJECT_SOURCE_DIR}/models")
