# The Python package's tests (pytest, label python), one ctest per test file so that ctest -j runs
# them side by side: the module from build/python on PYTHONPATH, run from the repository's root.
# pytest's exit status fails the ctest on any failing test (and on none collected: exit 5).
# Each file has its own --basetemp (build/tests/python/tmp-NAME, emptied by pytest at its start):
# the default, numbered folders under /tmp/pytest-of-USER shared by every pytest running at once,
# which each one prunes to the last three (pytest-dev/pytest#4245: a race between parallel runs
# that deletes another run's folder), is shared by no two ctests.
# Release only: scripts/test.sh leaves label python out of the sanitizer run (an extension under
# ASan needs the sanitizer runtime preloaded into the interpreter).
file(GLOB _sipline_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS _sipline_python_tests)
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name}
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
            "SIPLINE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "SIPLINE_BINARY_DIR=${PROJECT_BINARY_DIR}"
            "SIPLINE_PYTHON_INSTALL_DIR=${SIPLINE_PYTHON_INSTALL_DIR}"
            ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
            --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp-${name}
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600)
endforeach()
