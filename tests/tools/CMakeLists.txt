# tools: `sipline plot` (tools/plot.py) on the files of a short plan (data/kick_short.yaml, a few
# seconds). Registered outside the sanitizer build (tests/CMakeLists.txt): it exercises Python and
# the CLI, not library code. Each case is one ctest run of plot_test.cmake (label `tools`):
#   tools_plan                 sipline plan writes solution/certificate/trajectory/models (fixture)
#   tools_plot                 sipline plot writes every figure, each a non-empty PNG
#   tools_plot_partial         only trajectory.csv: the figures that need the rest are skipped
#   tools_plot_no_trajectory   a directory without trajectory.csv: non-zero exit, clear message
#   tools_plot_collisions      a plan with collision rows (tests/sip/data/planar_collide.yaml):
#                              collisions.json written, clearance.png and the stick figures drawn
#   tools_plot_contacts        a plan with an extra contact (data/planar_contact.yaml): contacts.png
#                              and the stick figure with the contacts marked
#   tools_plot_contacts_pyramid  a plan with friction pyramids (data/planar_contact_pyramid.yaml):
#                              contacts.png's certified bound of |F_t| / F_z from the pyramid's rows,
#                              against brute force and the plan's samples (plot_contacts_test.py)
#   tools_plot_simulation      sipline simulate on a copy of that plan (MuJoCo builds): simulation.png
#                              and tools/simulate_table.py's row
#   tools_plot_sources         each panel's numbers from the files the library writes: units from
#                              certificate.json (else figures.json), zmp.png's support phases
#                              (plot_sources_test.py)
#   tools_reproduce_tables     tools/reproduce.py's tables agree with the plan's JSON files
#   tools_simulate_held        tools/simulate_table.py's held-sole copies of the squat and the step
#                              load in sipline, only their tolerances replaced
# Without matplotlib the plot cases are skipped (plot.py exits 3, the script prints "SKIP:").
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(args -DSIPLINE=$<TARGET_FILE:sipline> -DPROBLEM=${CMAKE_CURRENT_SOURCE_DIR}/data/kick_short.yaml
         -DCOLLIDE=${PROJECT_SOURCE_DIR}/tests/sip/data/planar_collide.yaml
         -DCONTACT=${CMAKE_CURRENT_SOURCE_DIR}/data/planar_contact.yaml -DWORK=${work})
foreach(case plan plot plot_partial plot_no_trajectory plot_collisions plot_contacts)
  add_test(NAME tools_${case}
           COMMAND ${CMAKE_COMMAND} ${args} -DCASE=${case} -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.cmake)
  set_tests_properties(tools_${case} PROPERTIES LABELS tools TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIP: ")
endforeach()
set_tests_properties(tools_plan PROPERTIES FIXTURES_SETUP tools_plan_output)
set_tests_properties(tools_plot tools_plot_partial PROPERTIES FIXTURES_REQUIRED tools_plan_output)
# `sipline simulate` on that plan, its figure (simulation.png) and tools/simulate_table.py: with
# MuJoCo only (the simulate layer).
if(TARGET sipline_simulate)
  add_test(NAME tools_plot_simulation
           COMMAND ${CMAKE_COMMAND} ${args} -DCASE=plot_simulation -DTOOLS=${PROJECT_SOURCE_DIR}/tools
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.cmake)
  set_tests_properties(tools_plot_simulation PROPERTIES LABELS tools TIMEOUT 300
    SKIP_REGULAR_EXPRESSION "SKIP: " FIXTURES_REQUIRED tools_plan_output)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The figures' data sources: the plan's files, marked (plot_sources_test.py).
add_test(NAME tools_plot_sources
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_sources_test.py ${PROJECT_SOURCE_DIR}/tools
                 ${work}/plan ${work})
set_tests_properties(tools_plot_sources PROPERTIES LABELS tools FIXTURES_REQUIRED tools_plan_output)
# tools/reproduce.py (scripts/reproduce.sh): its tables against the files they summarise.
add_test(NAME tools_reproduce_tables
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_test.py ${PROJECT_SOURCE_DIR}/tools
                 ${work}/plan)
set_tests_properties(tools_reproduce_tables PROPERTIES LABELS tools FIXTURES_REQUIRED tools_plan_output)
# tools/simulate_table.py --plan's copies of the examples with tightened held soles.
add_test(NAME tools_simulate_held
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/simulate_table_test.py ${PROJECT_SOURCE_DIR}/tools
                 $<TARGET_FILE:sipline> ${work}/held)
set_tests_properties(tools_simulate_held PROPERTIES LABELS tools TIMEOUT 120)
# contacts.png's friction bound of a pyramid (tools/plot.py): its own plan, then the bounds.
add_test(NAME tools_plot_contacts_pyramid
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plot_contacts_test.py $<TARGET_FILE:sipline>
                 ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_SOURCE_DIR}/data/planar_contact_pyramid.yaml ${work})
set_tests_properties(tools_plot_contacts_pyramid PROPERTIES LABELS tools TIMEOUT 300)
# bench/zoo/zoo.py: a seeded generation of the problem zoo, every problem loaded by `sipline
# inspect` (no planning: seconds).
add_test(NAME tools_zoo_inspect
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/zoo_inspect_test.py
                 ${PROJECT_SOURCE_DIR}/bench/zoo/zoo.py $<TARGET_FILE:sipline> ${work})
set_tests_properties(tools_zoo_inspect PROPERTIES LABELS tools TIMEOUT 120)
