add_executable(sip_table1 table1.cpp)
target_compile_options(sip_table1 PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sip_table1 PRIVATE sipline::sip)

add_executable(sip_plan_bench plan_bench.cpp)
target_compile_options(sip_plan_bench PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sip_plan_bench PRIVATE sipline::sip)

add_executable(sip_payload_tightness payload_tightness.cpp)
target_compile_options(sip_payload_tightness PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sip_payload_tightness PRIVATE sipline::sip)

add_executable(sip_row_tightness row_tightness.cpp)
target_compile_options(sip_row_tightness PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sip_row_tightness PRIVATE sipline::sip)

# certify --motion's cost: a 30-DoF, 100-knot cubic-Hermite kick motion (issue 32).
add_executable(sip_motion_bench motion_bench.cpp)
target_compile_options(sip_motion_bench PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sip_motion_bench PRIVATE sipline::sip)
