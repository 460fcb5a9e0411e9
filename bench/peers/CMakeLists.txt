# The peer baseline (issue 14): the kick as direct collocation with IPOPT, certified by sipline.
# Optional: built only when pkg-config finds IPOPT (Debian: coinor-libipopt-dev); no library
# target depends on it, and the project configures without it.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT IPOPT_FOUND)
  message(STATUS "IPOPT not found (pkg-config ipopt): the peer baseline bench/peers is not built")
  return()
endif()
message(STATUS "IPOPT ${IPOPT_VERSION}: building the peer baseline peer_ipopt")

add_executable(peer_ipopt ipopt_collocation.cpp)
target_compile_options(peer_ipopt PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(peer_ipopt PRIVATE sipline::sip PkgConfig::IPOPT)

# The NLP's objective gradient and constraint Jacobian against central differences (the
# derivatives IPOPT is given), on the kick at its initial guess and at a perturbed point.
if(SIPLINE_BUILD_TESTS)
  add_test(NAME peers.ipopt_derivatives
           COMMAND peer_ipopt check "${PROJECT_SOURCE_DIR}/examples/kick.yaml" --grid-points 20
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(peers.ipopt_derivatives PROPERTIES LABELS peers TIMEOUT 600)
endif()

# The peer in the usual transcription (issue 32): Hermite–Simpson collocation (states at knots,
# torques as variables) with IPOPT, exported as knot files and certified by certify --motion.
add_executable(peer_collocation hermite_simpson.cpp)
target_compile_options(peer_collocation PRIVATE ${SIPLINE_WARNINGS})
target_link_libraries(peer_collocation PRIVATE sipline::sip PkgConfig::IPOPT)
# A smoke run of the peer on the planar swing (4 intervals): it solves, writes its knot file and
# certifies it (exit 0; the table on stdout).
if(SIPLINE_BUILD_TESTS)
  add_test(NAME peers.collocation_smoke
           COMMAND peer_collocation "${PROJECT_SOURCE_DIR}/tests/sip/data/planar_swing.yaml"
                   --intervals 4 --out "${CMAKE_CURRENT_BINARY_DIR}/collocation_smoke")
  set_tests_properties(peers.collocation_smoke PROPERTIES LABELS peers TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "\\| planar_swing \\| 5 \\| solved")
endif()
