# Helpers shared by every layer: one way to declare a layer, a test or a benchmark.

set(SIPLINE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)

# sipline_add_layer(NAME <layer> [SOURCES ...] [PUBLIC_DEPS ...] [FIND_DEPS "<find_dependency line>" ...])
# Declares the library target sipline_<layer> with alias sipline::<layer>, its install rules and
# the find_dependency() lines that its package component must run for a consumer.
function(sipline_add_layer)
  cmake_parse_arguments(A "" "NAME" "SOURCES;PUBLIC_DEPS;FIND_DEPS;COMPONENT_DEPS" ${ARGN})
  set(target sipline_${A_NAME})
  if(A_SOURCES)
    add_library(${target} STATIC ${A_SOURCES})
    target_compile_options(${target} PRIVATE ${SIPLINE_WARNINGS})
    # The layers' shared internal headers (common/: the number formatter), never installed.
    target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/common")
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(sipline::${A_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${A_NAME})
  target_compile_features(${target} ${scope} cxx_std_20)
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(A_PUBLIC_DEPS)
    target_link_libraries(${target} ${scope} ${A_PUBLIC_DEPS})
  endif()
  install(TARGETS ${target} EXPORT sipline-${A_NAME}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT sipline-${A_NAME}-targets NAMESPACE sipline::
    FILE sipline-${A_NAME}-targets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sipline)
  # Component metadata for the package config: dependencies and other components it needs.
  set(deps "")
  foreach(line IN LISTS A_FIND_DEPS)
    string(APPEND deps "${line}\n")
  endforeach()
  file(WRITE ${PROJECT_BINARY_DIR}/sipline-${A_NAME}-deps.cmake
    "# Generated: what component ${A_NAME} needs before its targets load.\n"
    "set(_sipline_${A_NAME}_components \"${A_COMPONENT_DEPS}\")\n${deps}")
  install(FILES ${PROJECT_BINARY_DIR}/sipline-${A_NAME}-deps.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sipline)
  set_property(GLOBAL APPEND PROPERTY SIPLINE_COMPONENTS ${A_NAME})
endfunction()

# Writes and installs siplineConfig.cmake for every layer declared so far.
function(sipline_install_package)
  get_property(components GLOBAL PROPERTY SIPLINE_COMPONENTS)
  set(SIPLINE_KNOWN_COMPONENTS "${components}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/siplineConfig.cmake.in
    ${PROJECT_BINARY_DIR}/siplineConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sipline)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/siplineConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/siplineConfig.cmake ${PROJECT_BINARY_DIR}/siplineConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sipline)
endfunction()

# sipline_add_test(NAME <name> SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable; each TEST() becomes a ctest test labelled with the layer.
function(sipline_add_test)
  cmake_parse_arguments(A "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_compile_options(${A_NAME} PRIVATE ${SIPLINE_WARNINGS} ${SIPLINE_TEST_COMPILE_OPTIONS})
  target_link_libraries(${A_NAME} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main)
  # One label (the layer): gtest_discover_tests writes PROPERTIES unquoted, so a list would
  # split. Select unit tests with `ctest -LE package`, a layer with `ctest -L <layer>`.
  gtest_discover_tests(${A_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${A_LABELS})
endfunction()

# sipline_add_bench(NAME <name> SOURCES ... LIBS ...)
function(sipline_add_bench)
  cmake_parse_arguments(A "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${A_NAME} ${A_SOURCES})
  target_compile_options(${A_NAME} PRIVATE ${SIPLINE_WARNINGS})
  target_link_libraries(${A_NAME} PRIVATE ${A_LIBS} benchmark::benchmark)
endfunction()
