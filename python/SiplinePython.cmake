# Included by the top CMakeLists.txt: option SIPLINE_PYTHON (the pybind11 module in python/, its
# pytest suite in tests/python), ON by default when pybind11 and a Python with numpy-ready
# headers are found. Not built in a sanitizer build (an extension under ASan needs the runtime
# preloaded into the interpreter; scripts/test.sh runs the python label in Release only).
set(_sipline_python_default OFF)
if(NOT SIPLINE_SANITIZE)
  # Debian packages pybind11/numpy/pytest for /usr/bin/python3: prefer it over a python3 earlier
  # on PATH (pyenv, venv) unless Python_EXECUTABLE is given.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(_sipline_python_default ON)
  endif()
endif()
option(SIPLINE_PYTHON "Build the sipline Python module (pybind11)" ${_sipline_python_default})
if(SIPLINE_PYTHON)
  if(NOT pybind11_FOUND)
    find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
    find_package(pybind11 2.6 CONFIG REQUIRED)
  endif()
  add_subdirectory(${CMAKE_CURRENT_LIST_DIR} ${PROJECT_BINARY_DIR}/python)
endif()
