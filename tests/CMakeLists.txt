# Unit tests mirror the headers: tests/<layer>/<header>_test.cpp, one executable per layer
# (tests/<layer>/CMakeLists.txt), registered with sipline_add_test().
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(layer taylor bspline dynamics sip)
  if(TARGET sipline_${layer} AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
if(NOT SIPLINE_SANITIZE)
  add_subdirectory(package)
endif()
