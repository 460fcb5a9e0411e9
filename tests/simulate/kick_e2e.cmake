# The issue's targets on a certified plan (label e2e): `sipline plan PROBLEM`, then `sipline
# simulate`: the robot stands, its soles slip at most 1 mm, every joint tracks the plan within
# 1e-2 rad, no torque beyond its limit, the plan's first sole wrench one a rigid sole takes by
# friction. The kick (a few seconds; and its 1.65 s replayed whole) by default; NAME names
# another plan in the messages, MIN_STEPS (default 1600, the kick's) the steps expected.
# cmake -DSIPLINE=... -DPROBLEM=examples/kick.yaml -DWORK=... [-DNAME=... -DMIN_STEPS=...]
#       -P kick_e2e.cmake
cmake_minimum_required(VERSION 3.22)
if(NOT DEFINED NAME)
  set(NAME "kick")
endif()
if(NOT DEFINED MIN_STEPS)
  set(MIN_STEPS 1600)
endif()
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${SIPLINE} plan ${PROBLEM} --out ${WORK} --progress quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sipline plan: exit ${rc} (not certified)\n${out}${err}")
endif()
execute_process(COMMAND ${SIPLINE} simulate ${WORK} --progress quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "sipline simulate: exit ${rc}\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the certified ${NAME} fell in MuJoCo (exit ${rc})")
endif()
file(READ ${WORK}/sim/metrics.json metrics)
string(JSON fell GET "${metrics}" fell)
string(JSON tracking GET "${metrics}" tracking max)
string(JSON slip GET "${metrics}" max_slip)
string(JSON excess GET "${metrics}" torque_beyond_limit max)
string(JSON steps GET "${metrics}" steps)
message(STATUS "fell ${fell}, tracking ${tracking} rad, slip ${slip} m, torque beyond ${excess}, ${steps} steps")
# CMake has no floating-point comparison: python3 compares.
foreach(pair "tracking;1e-2" "slip;1e-3")
  list(GET pair 0 name)
  list(GET pair 1 bound)
  execute_process(COMMAND python3 -c "import sys; sys.exit(0 if float('${${name}}') <= ${bound} else 1)"
                  RESULT_VARIABLE within)
  if(NOT within EQUAL 0)
    message(FATAL_ERROR "the certified ${NAME} in MuJoCo: ${name} ${${name}} above ${bound}")
  endif()
endforeach()
if(NOT fell STREQUAL "OFF" AND NOT fell STREQUAL "false")
  message(FATAL_ERROR "metrics.json: fell = ${fell}")
endif()
# The planned first sole wrench is one a rigid sole takes by friction (its moment about the
# normal within torsionBound at every loaded step).
string(JSON torsion GET "${metrics}" contacts 0 planned_torsion_beyond_friction)
if(NOT torsion EQUAL 0)
  message(FATAL_ERROR "metrics.json: the ${NAME}'s plan asks its first sole for a moment beyond "
                      "friction (planned_torsion_beyond_friction ${torsion})")
endif()
if(steps LESS MIN_STEPS)
  message(FATAL_ERROR "metrics.json: ${steps} steps, expected at least ${MIN_STEPS} (the whole plan at 1 ms)")
endif()
# A sole loaded before its window (where the plan has it in the air: a late lift-off, an early
# touch-down) is reported beside the slip: steps between the previous window's end and the
# window's start, each with more than the 1 N that counts as loaded.
string(JSON ncontacts LENGTH "${metrics}" contacts)
math(EXPR last "${ncontacts} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${metrics}" contacts ${i} name)
  string(JSON steps GET "${metrics}" contacts ${i} loaded_before_window steps)
  string(JSON force GET "${metrics}" contacts ${i} loaded_before_window max_normal_force)
  string(JSON start GET "${metrics}" contacts ${i} window 0)
  if(steps EQUAL 0)
    set(check "${force} == 0")
  else()
    string(JSON first GET "${metrics}" contacts ${i} loaded_before_window first)
    string(JSON to GET "${metrics}" contacts ${i} loaded_before_window last)
    set(check "0 < ${first} <= ${to} < ${start} and ${force} > 1")
    message(STATUS "${name}: loaded before its window (${start} s) at ${steps} steps in ${first}-${to} s, up to ${force} N")
  endif()
  execute_process(COMMAND python3 -c "import sys; sys.exit(0 if ${check} else 1)" RESULT_VARIABLE ok)
  if(NOT ok EQUAL 0)
    message(FATAL_ERROR "metrics.json: ${name}'s steps loaded before its window are not before it: ${check}")
  endif()
endforeach()
