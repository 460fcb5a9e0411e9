# MuJoCo's CMake package, as Debian 12 ships it (libmujoco-dev 2.2.2): its imported target
# names /usr/include/libqhull_r/ among its include directories, a folder the package does not
# install, and CMake refuses an imported target with a missing include directory. Drop the
# directories that do not exist (MuJoCo's public headers do not include qhull's).
# Used in the build tree (simulate/CMakeLists.txt) and by an installed package's consumers
# (the simulate component's dependencies, cmake/siplineConfig.cmake.in).
find_package(mujoco CONFIG QUIET)
if(TARGET mujoco::mujoco)
  get_target_property(_sipline_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_sipline_mujoco_kept "")
  foreach(_sipline_dir IN LISTS _sipline_mujoco_includes)
    if(EXISTS "${_sipline_dir}")
      list(APPEND _sipline_mujoco_kept "${_sipline_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_sipline_mujoco_kept}")
endif()
