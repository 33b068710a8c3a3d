# `cmake --build build --target bench` builds and runs the benchmark and prints its figures.
add_executable(gyrosphere_bench bench.cpp)
target_link_libraries(gyrosphere_bench PRIVATE gyrosphere_app)
# The start-up and sweep figures start the program itself.
target_compile_definitions(gyrosphere_bench PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(gyrosphere_bench gyrosphere)
add_custom_target(bench COMMAND gyrosphere_bench DEPENDS gyrosphere_bench USES_TERMINAL)

# `cmake --build build --target bench_gui` runs the window benchmark under a virtual display.
add_executable(gyrosphere_bench_gui bench_gui.cpp)
target_link_libraries(gyrosphere_bench_gui PRIVATE gyrosphere_ui)
find_program(XVFB_RUN_BENCH xvfb-run)
add_custom_target(bench_gui COMMAND ${XVFB_RUN_BENCH} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:gyrosphere_bench_gui>
  DEPENDS gyrosphere_bench_gui USES_TERMINAL)

# `cmake --build build --target bench_monkey` runs the monkey test for 30 minutes (seed 1 unless
# GYRO_MONKEY_SEED is set) and prints its episodes, actions and failed properties.
if(TARGET test_monkey)
  add_custom_target(bench_monkey COMMAND ${CMAKE_COMMAND} -E env GYRO_MONKEY_SECONDS=1800 QT_QPA_PLATFORM=xcb
    ${XVFB_RUN_BENCH} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_monkey> DEPENDS test_monkey USES_TERMINAL)
endif()

# `cmake --build build --target bench_figures_memory`: --figures of a run of the allowed maximum
# of 10^7 samples, its peak memory measured (about a minute).
add_custom_target(bench_figures_memory COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures_memory.sh $<TARGET_FILE:gyrosphere>
  DEPENDS gyrosphere USES_TERMINAL)

# `gyrosphere_linearise` prints the eigenvalues of the model linearised about the goal with the
# goal controller (core/control/goal.h) closed (docs/control.md).
add_executable(gyrosphere_linearise linearise.cpp)
target_link_libraries(gyrosphere_linearise PRIVATE gyrosphere_core)

# `cmake --build build --target bench_goal` runs the goal controller's benchmark (the measured
# targets of docs/control.md: Case 3 to the goal, the Monte-Carlo, the circle, the study's cost).
add_executable(gyrosphere_bench_goal goal.cpp)
target_link_libraries(gyrosphere_bench_goal PRIVATE gyrosphere_app)
target_compile_definitions(gyrosphere_bench_goal PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(gyrosphere_bench_goal gyrosphere)
add_custom_target(bench_goal COMMAND gyrosphere_bench_goal DEPENDS gyrosphere_bench_goal USES_TERMINAL)
