# sipline::sip — semi-infinite problems: evaluation, Ceres solve, certification; the `sipline` CLI.
#
# sip/include is public. sip/src is private, its folders in the order data flows:
#   problem/  problem files, the resolved problem, options     rows/  the row expressions
#   evaluate/ the three evaluation methods, samples           solve/ residual blocks, ALM, plan
#   certify/  the certificate                                 io/    the files
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the problem hash and motion digest

# The Taylor orders sip instantiates: each costs one heavy translation unit (the dynamics on
# TaylorModel<N, M> in three remainder modes).
set(SIPLINE_SIP_ORDERS "5;10" CACHE STRING "Taylor orders the sip layer instantiates (any subset of 2..12)")
set(_orders "")
foreach(_o IN LISTS SIPLINE_SIP_ORDERS)
  if(NOT _o MATCHES "^[0-9]+$" OR _o LESS 2 OR _o GREATER 12)
    message(FATAL_ERROR "SIPLINE_SIP_ORDERS: '${_o}' is not a Taylor order in 2..12 (got '${SIPLINE_SIP_ORDERS}')")
  endif()
  list(APPEND _orders ${_o})
endforeach()
if(NOT _orders)
  message(FATAL_ERROR "SIPLINE_SIP_ORDERS: name at least one Taylor order in 2..12")
endif()
list(REMOVE_DUPLICATES _orders)
list(SORT _orders COMPARE NATURAL)
string(JOIN ", " SIPLINE_SIP_ORDERS_CSV ${_orders})
# The default Taylor order (a problem without `order:`, the options' defaults): the paper's 10
# when it is built, else the largest built order below it, else the smallest built one.
set(SIPLINE_SIP_DEFAULT_ORDER "")
foreach(_o IN LISTS _orders)
  if(_o LESS_EQUAL 10)
    set(SIPLINE_SIP_DEFAULT_ORDER ${_o})
  elseif(SIPLINE_SIP_DEFAULT_ORDER STREQUAL "")
    set(SIPLINE_SIP_DEFAULT_ORDER ${_o})
  endif()
endforeach()
set(_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
configure_file(cmake/taylor_orders.hpp.in "${_generated}/include/sipline/sip/taylor_orders.hpp" @ONLY)
set(_order_sources "")
foreach(SIPLINE_ORDER IN LISTS _orders)
  configure_file(cmake/instantiate_order.cpp.in "${_generated}/src/instantiate_order_${SIPLINE_ORDER}.cpp" @ONLY)
  list(APPEND _order_sources "${_generated}/src/instantiate_order_${SIPLINE_ORDER}.cpp")
endforeach()

sipline_add_layer(NAME sip
  SOURCES src/problem/problem_spec.cpp src/problem/problem.cpp src/problem/options.cpp
    src/problem/uncertain.cpp
    src/problem/collisions.cpp
          src/rows/instantiate_plain.cpp src/rows/instantiate_jet.cpp src/rows/rows.cpp
          src/evaluate/evaluate.cpp src/evaluate/samples.cpp
          src/solve/alm.cpp src/solve/interval_block.cpp src/solve/instant_block.cpp
          src/solve/grid_block.cpp src/solve/derivative_limit_block.cpp src/solve/track_block.cpp
          src/solve/plan.cpp
          src/solve/analytic_interval_block.cpp src/solve/interval_setup.cpp
          src/solve/dense_kernels.cpp
          src/certify/certify.cpp src/certify/offset_box.cpp src/io/io.cpp src/io/plan_files.cpp src/io/figure_facts.cpp
          src/io/motion.cpp
          src/util/parallel.cpp
          src/util/hash.cpp
          src/testing.cpp
          ${_order_sources}
  PUBLIC_DEPS sipline::bspline sipline::dynamics Ceres::ceres
  COMPONENT_DEPS "taylor;bspline;dynamics"
  FIND_DEPS "find_dependency(Ceres)" "find_dependency(yaml-cpp)" "find_dependency(nlohmann_json 3)"
            "find_dependency(OpenSSL COMPONENTS Crypto)")
target_include_directories(sipline_sip
  PUBLIC $<BUILD_INTERFACE:${_generated}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sipline_sip PRIVATE yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)
# A switch over a closed enum has no default: a missing case is an error (the row families'
# dispatch, src/rows/rows.hpp, is the one switch over RowType).
target_compile_options(sipline_sip PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror=switch>)
# The optimiser's dense loops (never a certified bound, src/solve/dense_kernels.hpp) may fuse
# multiply-adds; everything else keeps taylor's -ffp-contract=off.
set_source_files_properties(src/solve/dense_kernels.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=fast>")
# The fuzz build (clang, sanitizers) refuses the x86-64-v3 clone's AVX vector returns: one plain
# version there (the loaders it fuzzes never run the optimiser's kernels).
if(SIPLINE_FUZZ)
  set_source_files_properties(src/solve/dense_kernels.cpp PROPERTIES
    COMPILE_DEFINITIONS SIPLINE_NO_TARGET_CLONES)
endif()
install(FILES "${_generated}/include/sipline/sip/taylor_orders.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sipline/sip)

# The files the command ships, in the build tree as in an installed prefix: share/sipline beside
# the executable's folder (tools/data_dir.hpp), so neither has a path of the source tree.
set(SIPLINE_DATA_BUILD_DIR "${PROJECT_BINARY_DIR}/share/sipline" CACHE INTERNAL "share/sipline of the build tree")
# tools/plot.py is the entry point of the package tools/sipline_plot (SIPLINE_PLOT_MODULES).
set(_scripts "${PROJECT_SOURCE_DIR}/tools/plot.py" "${PROJECT_SOURCE_DIR}/tools/reproduce.py")
set(SIPLINE_PLOT_MODULES __init__ clearance common contacts geometry inputs joints models poses rows
    simulation stick zmp CACHE INTERNAL "the modules of tools/sipline_plot")
set(_plot_package "")
foreach(_m IN LISTS SIPLINE_PLOT_MODULES)
  list(APPEND _plot_package "${PROJECT_SOURCE_DIR}/tools/sipline_plot/${_m}.py")
endforeach()
set(_scripts_out "")
foreach(_s IN LISTS _scripts _plot_package)
  file(RELATIVE_PATH _name "${PROJECT_SOURCE_DIR}/tools" "${_s}")
  add_custom_command(OUTPUT "${SIPLINE_DATA_BUILD_DIR}/tools/${_name}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_s}" "${SIPLINE_DATA_BUILD_DIR}/tools/${_name}"
    DEPENDS "${_s}" VERBATIM)
  list(APPEND _scripts_out "${SIPLINE_DATA_BUILD_DIR}/tools/${_name}")
endforeach()
add_custom_target(sipline_scripts ALL DEPENDS ${_scripts_out})
install(PROGRAMS ${_scripts} DESTINATION ${CMAKE_INSTALL_DATADIR}/sipline/tools)
install(FILES ${_plot_package} DESTINATION ${CMAKE_INSTALL_DATADIR}/sipline/tools/sipline_plot)

add_executable(sipline tools/sipline_main.cpp tools/view_command.cpp tools/data_dir.cpp)
add_dependencies(sipline sipline_scripts)
target_compile_options(sipline PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(sipline PRIVATE sipline::sip nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS sipline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
