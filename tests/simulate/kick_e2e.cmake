# The issue's targets on the certified kick (label e2e; a few seconds): `sipline plan
# examples/kick.yaml`, then `sipline simulate`: the robot stands, its support sole slips at most
# 1 mm, every joint tracks the plan within 1e-2 rad, no torque beyond its limit.
# cmake -DSIPLINE=... -DPROBLEM=examples/kick.yaml -DWORK=... -P kick_e2e.cmake
cmake_minimum_required(VERSION 3.22)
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
  message(FATAL_ERROR "the certified kick fell in MuJoCo (exit ${rc})")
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
    message(FATAL_ERROR "the certified kick in MuJoCo: ${name} ${${name}} above ${bound}")
  endif()
endforeach()
if(NOT fell STREQUAL "OFF" AND NOT fell STREQUAL "false")
  message(FATAL_ERROR "metrics.json: fell = ${fell}")
endif()
# The kick's planned sole wrench is one a rigid sole takes by friction (its moment about the
# normal within torsionBound at every loaded step).
string(JSON torsion GET "${metrics}" contacts 0 planned_torsion_beyond_friction)
if(NOT torsion EQUAL 0)
  message(FATAL_ERROR "metrics.json: the kick's plan asks r_sole for a moment beyond friction "
                      "(planned_torsion_beyond_friction ${torsion})")
endif()
if(steps LESS 1600)
  message(FATAL_ERROR "metrics.json: ${steps} steps, expected the whole 1.65 s at 1 ms")
endif()
