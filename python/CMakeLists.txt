# The `sipline` Python package: a pybind11 extension `sipline._sipline` over the public C++ API
# (one translation unit per layer, so the module compiles in a few units) and the pure-Python
# package around it. In the build tree the package is build/python/sipline (PYTHONPATH=
# build/python); installed, it goes to PREFIX/${SIPLINE_PYTHON_INSTALL_DIR}/sipline.
#
# The interpreter: Debian packages pybind11, numpy, pytest and dask for /usr/bin/python3, so that
# one is used unless Python_EXECUTABLE is given (a pyenv or venv python earlier on PATH often
# lacks numpy).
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
  src/module.cpp src/taylor_bindings.cpp src/bspline_bindings.cpp src/dynamics_bindings.cpp src/sip_bindings.cpp)
target_link_libraries(_sipline PRIVATE sipline::sip)
target_compile_options(_sipline PRIVATE ${SIPLINE_WARNINGS})
set(_sipline_package_dir "${CMAKE_CURRENT_BINARY_DIR}/sipline")
set_target_properties(_sipline PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${_sipline_package_dir}")

# The pure-Python files of the package, copied next to the extension at build time.
set(_sipline_py_sources sipline/__init__.py)
set(_sipline_py_outputs "")
foreach(f IN LISTS _sipline_py_sources)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND _sipline_py_outputs "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
add_custom_target(sipline_python ALL DEPENDS _sipline ${_sipline_py_outputs})

# Component `python`: `cmake --install build --component python` installs the package alone.
install(TARGETS _sipline LIBRARY DESTINATION "${SIPLINE_PYTHON_INSTALL_DIR}/sipline" COMPONENT python)
install(FILES ${_sipline_py_sources} DESTINATION "${SIPLINE_PYTHON_INSTALL_DIR}/sipline"
        COMPONENT python)

if(SIPLINE_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
