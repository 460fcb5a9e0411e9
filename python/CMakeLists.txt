# The `sipline` Python package: a pybind11 extension `sipline._sipline` over the public C++ API
# (one translation unit per layer, so the module compiles in a few units) and the pure-Python
# package around it. In the build tree the package is build/python/sipline (PYTHONPATH=
# build/python); installed, it goes to PREFIX/${SIPLINE_PYTHON_INSTALL_DIR}/sipline.
# The package carries the command line too: PACKAGE/bin/sipline (in the build tree a symlink to
# the built `sipline`, installed a copy beside PACKAGE/share/sipline, the data it reads), which
# `python -m sipline` and sipline.cli() run. The interpreter: SiplinePython.cmake.
# Install directory, relative to the prefix: where Debian's python3 looks, lib/python3/dist-packages
# under /usr and lib/python3.X/dist-packages under any other prefix (/usr/local, /opt/...).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_sipline_python_dir "lib/python3/dist-packages")
else()
  set(_sipline_python_dir "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
endif()
set(SIPLINE_PYTHON_INSTALL_DIR "${_sipline_python_dir}" CACHE STRING
    "Where the sipline Python package is installed, relative to the prefix")

pybind11_add_module(_sipline MODULE NO_EXTRAS
  src/module.cpp src/taylor_bindings.cpp src/bspline_bindings.cpp src/dynamics_bindings.cpp
  src/sip_bindings.cpp src/problem_bindings.cpp src/result_bindings.cpp src/motion_bindings.cpp)
target_link_libraries(_sipline PRIVATE sipline::sip)
target_compile_options(_sipline PRIVATE ${SIPLINE_WARNINGS})
set(_sipline_package_dir "${CMAKE_CURRENT_BINARY_DIR}/sipline")
set_target_properties(_sipline PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${_sipline_package_dir}")

# The pure-Python files of the package, copied next to the extension at build time, and
# _version.py (the CMake project's version).
set(_sipline_py_sources sipline/__init__.py sipline/__main__.py sipline/_cli.py sipline/_travel.py
    sipline/_signatures.py sipline/py.typed)
set(_sipline_py_outputs "")
foreach(f IN LISTS _sipline_py_sources)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND _sipline_py_outputs "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
configure_file(sipline/_version.py.in "${_sipline_package_dir}/_version.py" @ONLY)
# PACKAGE/bin/sipline in the build tree: a symlink, so that the command finds its data
# (share/sipline beside its own bin/, resolved through /proc/self/exe) in the build tree.
set(_sipline_cli_link "${_sipline_package_dir}/bin/sipline")
add_custom_command(OUTPUT "${_sipline_cli_link}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_sipline_package_dir}/bin"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "$<TARGET_FILE:sipline>" "${_sipline_cli_link}"
  DEPENDS sipline VERBATIM)
# PACKAGE/_sipline.pyi: the extension's stubs, made by mypy's stubgen on the built module
# (make_stubs.py; Debian python3-mypy), for help-less readers, IDEs and mypy (py.typed).
execute_process(COMMAND "${Python_EXECUTABLE}" -c "import mypy.stubgen"
                RESULT_VARIABLE _sipline_no_stubgen OUTPUT_QUIET ERROR_QUIET)
set(_sipline_stubs "")
if(_sipline_no_stubgen EQUAL 0)
  set(_sipline_stubs "${_sipline_package_dir}/_sipline.pyi")
  add_custom_command(OUTPUT "${_sipline_stubs}"
    COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py" "${CMAKE_CURRENT_BINARY_DIR}"
    DEPENDS _sipline ${_sipline_py_outputs} "${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py"
    COMMENT "python: stubgen -> sipline/_sipline.pyi" VERBATIM)
else()
  message(STATUS "sipline Python module: no .pyi stubs (${Python_EXECUTABLE} lacks mypy: apt-get install python3-mypy)")
endif()
add_custom_target(sipline_python ALL DEPENDS _sipline ${_sipline_py_outputs} "${_sipline_cli_link}"
                  ${_sipline_stubs})
# The package carries the viewer's page (installed below): setup.py builds the target
# sipline_python alone, which must bring everything the component `python` installs.
if(TARGET sipline_viewer)
  add_dependencies(sipline_python sipline_viewer)
endif()

# Component `python`: `cmake --install build --component python` installs the package alone,
# with the command line and its data inside it (what pyproject.toml's wheel holds).
set(_sipline_py_install "${SIPLINE_PYTHON_INSTALL_DIR}/sipline")
install(TARGETS _sipline LIBRARY DESTINATION "${_sipline_py_install}" COMPONENT python)
install(FILES ${_sipline_py_sources} "${_sipline_package_dir}/_version.py" ${_sipline_stubs}
        DESTINATION "${_sipline_py_install}" COMPONENT python)
install(TARGETS sipline RUNTIME DESTINATION "${_sipline_py_install}/bin" COMPONENT python)
install(PROGRAMS "${PROJECT_SOURCE_DIR}/tools/plot.py" "${PROJECT_SOURCE_DIR}/tools/reproduce.py"
        DESTINATION "${_sipline_py_install}/share/sipline/tools" COMPONENT python)
foreach(_m IN LISTS SIPLINE_PLOT_MODULES)
  install(FILES "${PROJECT_SOURCE_DIR}/tools/sipline_plot/${_m}.py"
          DESTINATION "${_sipline_py_install}/share/sipline/tools/sipline_plot" COMPONENT python)
endforeach()
if(TARGET sipline_viewer)
  install(FILES "${PROJECT_BINARY_DIR}/share/sipline/viewer/sipline-view.html"
          DESTINATION "${_sipline_py_install}/share/sipline/viewer" COMPONENT python)
endif()

if(SIPLINE_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
