# sipline::sip — semi-infinite problems: evaluation, Ceres solve, certification; the `sipline` CLI.
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

sipline_add_layer(NAME sip
  SOURCES src/problem_spec.cpp src/problem.cpp src/alm.cpp src/residuals.cpp src/evaluate.cpp
          src/certify.cpp src/plan.cpp src/io.cpp
  PUBLIC_DEPS sipline::bspline sipline::dynamics Ceres::ceres
  COMPONENT_DEPS "taylor;bspline;dynamics"
  FIND_DEPS "find_dependency(Ceres)" "find_dependency(yaml-cpp)" "find_dependency(nlohmann_json 3)")
target_link_libraries(sipline_sip PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

add_executable(sipline tools/sipline_main.cpp tools/view_command.cpp)
target_compile_options(sipline PRIVATE ${SIPLINE_WARNINGS})
target_compile_definitions(sipline PRIVATE SIPLINE_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools"
                                           SIPLINE_VIEWER_BUNDLE="${PROJECT_BINARY_DIR}/viewer/sipline-view.html")
target_link_libraries(sipline PRIVATE sipline::sip nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS sipline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
