sipline_add_test(NAME sip_test
  SOURCES problem_spec_test.cpp
  LIBS sipline::sip GTest::gmock
  LABELS sip)
