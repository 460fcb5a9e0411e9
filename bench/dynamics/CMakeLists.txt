# Benchmarks of the dynamics layer: rnea on the 30-DoF hrp2_like model in double, ceres::Jet and
# (when the taylor layer is built) TaylorModel<5>/<10> in each remainder mode.
find_package(Ceres REQUIRED)
set(_dyn_bench_libs sipline::dynamics Ceres::ceres)
if(TARGET sipline::taylor)
  list(APPEND _dyn_bench_libs sipline::taylor)
endif()
sipline_add_bench(NAME dynamics_bench SOURCES dynamics_bench.cpp derivatives_bench.cpp LIBS ${_dyn_bench_libs})
target_compile_definitions(dynamics_bench PRIVATE
  SIPLINE_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../models"
  $<$<TARGET_EXISTS:sipline::taylor>:SIPLINE_BENCH_TAYLOR=1>)
