# `cmake --build build --target bench` builds and runs the benchmark and prints its figures.
add_executable(gyrosphere_bench bench.cpp)
target_link_libraries(gyrosphere_bench PRIVATE gyrosphere_core)
add_custom_target(bench COMMAND gyrosphere_bench DEPENDS gyrosphere_bench USES_TERMINAL)
