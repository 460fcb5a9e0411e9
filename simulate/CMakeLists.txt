# sipline::simulate — a plan replayed in MuJoCo (optional: built when MuJoCo is found).
# The robot's MJCF from sipline's own Model, the scene from the problem (free base, soles,
# collision geometry, obstacles, ground), and `sipline simulate DIR`. A consumer of the public
# API of sip and dynamics; no other layer depends on it.
include(${PROJECT_SOURCE_DIR}/cmake/SiplineMujoco.cmake)
if(NOT TARGET mujoco::mujoco)
  message(STATUS "sipline: MuJoCo not found (Debian: apt-get install libmujoco-dev): "
                 "sipline::simulate and `sipline simulate` are not built")
  return()
endif()

sipline_add_layer(NAME simulate
  SOURCES src/free_joint.cpp src/mjcf.cpp src/mujoco_model.cpp src/simulate.cpp
  PUBLIC_DEPS sipline::sip mujoco::mujoco
  COMPONENT_DEPS "taylor;bspline;dynamics;sip"
  FIND_DEPS "include(\"\${CMAKE_CURRENT_LIST_DIR}/SiplineMujoco.cmake\")"
            "if(NOT TARGET mujoco::mujoco)\n  set(sipline_FOUND FALSE)\n  set(sipline_NOT_FOUND_MESSAGE \"sipline: component simulate needs MuJoCo (find_package(mujoco))\")\n  return()\nendif()")
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(sipline_simulate PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(sipline_simulate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/SiplineMujoco.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sipline)

# The command line gains `sipline simulate` (sip/tools/sipline_main.cpp; without MuJoCo the
# command says how to get it).
if(TARGET sipline)
  target_link_libraries(sipline PRIVATE sipline::simulate)
  target_compile_definitions(sipline PRIVATE SIPLINE_HAVE_SIMULATE=1)
endif()
