# Under the sanitizers every error ends the test; leaks are judged, less Qt's own (lsan.supp).
set(GYRO_TEST_ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
set(GYRO_TEST_TIMEOUT 300)
if(GYRO_ASAN OR GYRO_FUZZ)
  set(GYRO_TEST_TIMEOUT 900)  # s: test_steppers alone took 95 s under ASan and UBSan on a busy 2-core machine
  list(APPEND GYRO_TEST_ENVIRONMENT "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1"
       "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
       "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The test executables parse the same large headers (QtTest, QtWidgets, QCustomPlot, Eigen): about 10 s of a test's 10-11 s compile. They share precompiled headers, one for each set
# of libraries a test links (a precompiled header holds only under the definitions it was made
# with), each made once by a small donor target. -Winvalid-pch says when one is not taken.
set(GYRO_TEST_PCH_HEADERS <QtTest> <algorithm> <cmath> <map> <random> <string> <vector>)
set(GYRO_TEST_PCH_CORE_HEADERS ${GYRO_TEST_PCH_HEADERS} <Eigen/Core> <Eigen/Geometry>)
set(GYRO_TEST_PCH_WINDOW_HEADERS ${GYRO_TEST_PCH_CORE_HEADERS} <QtWidgets> <qcustomplot.h>)
function(gyro_test_pch name)
  string(MAKE_C_IDENTIFIER "${ARGN}" libraries)
  set(donor gyro_test_pch_${libraries})
  if(NOT TARGET ${donor})
    add_library(${donor} OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/pch_donor.cpp)
    target_link_libraries(${donor} PRIVATE ${ARGN} Qt6::Test)
    target_include_directories(${donor} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    if("gyrosphere_ui" IN_LIST ARGN)
      target_precompile_headers(${donor} PRIVATE ${GYRO_TEST_PCH_WINDOW_HEADERS})
    elseif("${ARGN}" MATCHES "gyrosphere_")
      target_precompile_headers(${donor} PRIVATE ${GYRO_TEST_PCH_CORE_HEADERS})
    else()
      target_precompile_headers(${donor} PRIVATE ${GYRO_TEST_PCH_HEADERS})
    endif()
  endif()
  target_precompile_headers(${name} REUSE_FROM ${donor})
  target_compile_options(${name} PRIVATE -Winvalid-pch)
  # A test includes its moc output itself; the generated file left to AUTOMOC is empty, and loading
  # the header for it would cost 1-2 s.
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
    TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endfunction()

# One QtTest executable per concept; all run on the offscreen platform.
function(gyro_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gyro_test_pch(${name} ${ARGN})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${GYRO_TEST_ENVIRONMENT}" TIMEOUT ${GYRO_TEST_TIMEOUT})
endfunction()

# The fuzz corpus (seeds and every reproducer) through the readers, in every build; the
# fuzzing itself is scripts/fuzz.
add_library(gyrosphere_fuzz_entry STATIC fuzz/fuzz_entry.cpp)
target_link_libraries(gyrosphere_fuzz_entry PUBLIC gyrosphere_app)
add_executable(fuzz_corpus fuzz/fuzz_corpus.cpp)
target_link_libraries(fuzz_corpus PRIVATE gyrosphere_fuzz_entry)
add_test(NAME fuzz_corpus COMMAND fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(fuzz_corpus PROPERTIES ENVIRONMENT "${GYRO_TEST_ENVIRONMENT}" TIMEOUT 300)
if(GYRO_FUZZ)
  add_executable(fuzz_files fuzz/fuzz_files.cpp)
  target_link_libraries(fuzz_files PRIVATE gyrosphere_fuzz_entry)
  target_link_options(fuzz_files PRIVATE -fsanitize=fuzzer)
endif()

gyro_add_test(test_kinematics gyrosphere_files)
gyro_add_test(test_parameters gyrosphere_files)
gyro_add_test(test_case1 gyrosphere_files)
gyro_add_test(test_contact gyrosphere_files)
gyro_add_test(test_pendulum gyrosphere_files)
gyro_add_test(test_steppers gyrosphere_files)
gyro_add_test(test_simulation gyrosphere_files)
gyro_add_test(test_properties gyrosphere_files)
gyro_add_test(test_ledger gyrosphere_files)
gyro_add_test(test_precession gyrosphere_files)
gyro_add_test(test_timeline gyrosphere_files)
gyro_add_test(test_control gyrosphere_files)
gyro_add_test(test_goal gyrosphere_app)
gyro_add_test(test_cli gyrosphere_app)
target_compile_definitions(test_cli PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(test_cli gyrosphere)

# The headless runner's contract, checked by the shared script when it lies beside the project.
set(GYRO_CONTRACT ${CMAKE_SOURCE_DIR}/../shared/checks/contract.py)
if(EXISTS ${GYRO_CONTRACT})
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME contract COMMAND ${Python3_EXECUTABLE} ${GYRO_CONTRACT} $<TARGET_FILE:gyrosphere>)
  set_tests_properties(contract PROPERTIES TIMEOUT 600)
endif()

gyro_add_test(test_files gyrosphere_app)
gyro_add_test(test_sampleplan gyrosphere_app)
target_compile_definitions(test_sampleplan PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(test_sampleplan gyrosphere)
# The source tree, for the check that every read goes through the one reader.
target_compile_definitions(test_files PRIVATE GYRO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The window's settings check (a header of ui/widgets), without linking the window.
target_include_directories(test_files PRIVATE ${CMAKE_BINARY_DIR}/include/ui_widgets)

# A headless run loads no window library; --figures loads libgyrosphere-window.so; without it the
# window fails with exit 4 and a message.
gyro_add_test(test_windowlibrary Qt6::Core)
target_compile_definitions(test_windowlibrary PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(test_windowlibrary gyrosphere)
if(TARGET gyrosphere_script)
  target_compile_definitions(test_windowlibrary PRIVATE GYRO_SCRIPT_LIBRARY_BUILT)
endif()

# Sweeps as slices and as a job list run by GNU parallel, merged; the sweep figures.
gyro_add_test(test_sweep Qt6::Gui)
target_compile_definitions(test_sweep PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>"
  GYRO_SLURM_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/slurm-sweep.sbatch")
add_dependencies(test_sweep gyrosphere)

# The window's run, saved and exported, against the headless replay of its session.
gyro_add_test(test_replay gyrosphere_ui)
target_compile_definitions(test_replay PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(test_replay gyrosphere)

# The window, offscreen (never a 3D window there).
gyro_add_test(test_gui gyrosphere_ui)
gyro_add_test(test_instruments gyrosphere_ui)
gyro_add_test(test_plots gyrosphere_ui)
gyro_add_test(test_statusline gyrosphere_ui)
if(GYRO_TSAN)
  # Debian's Qt is not instrumented: its own locks are invisible to ThreadSanitizer, so accesses
  # made inside Qt's libraries are not judged; every access in gyrosphere's code still is.
  # test_replay starts the headless program with QProcess (a fork of a threaded process).
  set_tests_properties(test_gui test_replay PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;TSAN_OPTIONS=ignore_noninstrumented_modules=1 halt_on_error=1 die_after_fork=0")
endif()

# The tests of the window's 3D view need GL: under a virtual X display (xvfb-run) with Mesa's
# software renderer. Without xvfb-run they are not built, and configuring says so.
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(STATUS "xvfb-run not found: the window tests (test_gui3d, test_scrub, test_video, test_presentation, "
                 "test_monkey, translations, window_small_screen) are not built; install xvfb to run them")
endif()

# gyro_add_window_test(NAME [TIMEOUT S]): the QtTest NAME.cpp of the window, run under a
# 1920x1080 virtual X display; it may start the program (GYROSPHERE_EXE).
function(gyro_add_window_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "")
  if(NOT XVFB_RUN)
    return()
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gyrosphere_ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gyro_test_pch(${name} gyrosphere_ui)
  target_compile_definitions(${name} PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
  add_dependencies(${name} gyrosphere)
  add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT} ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endfunction()

# The 3D view, its camera and its key.
gyro_add_window_test(test_gui3d)
# The 3D view's paths on the floor, their width measured in a frame.
gyro_add_window_test(test_scenepaths)
# The goal tool: Ctrl+click on the floor, waypoints and their drag, undo, Reset, Clear Goal, the replay.
gyro_add_window_test(test_goaltool)

# The window in German (LANG=de_DE.UTF-8), offscreen; then every text of the sources translated,
# and the program itself opening a German window under that locale.
gyro_add_test(test_translation gyrosphere_ui)
set_tests_properties(test_translation PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LANG=de_DE.UTF-8;LC_ALL=;LANGUAGE=")
if(XVFB_RUN)
  add_test(NAME translations COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${Python3_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/translation_check.py ${CMAKE_SOURCE_DIR} $<TARGET_FILE:gyrosphere> ${GYRO_LUPDATE} ${GYRO_LUPDATE_ARGS})
  set_tests_properties(translations PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endif()

# A session of an older format version opens and replays to the bit (docs/dev/session-format.md).
gyro_add_test(test_sessionformat Qt6::Core)
target_compile_definitions(test_sessionformat PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>"
  GYRO_TEST_SESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/sessions")
add_dependencies(test_sessionformat gyrosphere)

# Numbers in files stay in the C locale under a locale that writes decimal commas.
gyro_add_test(test_locale Qt6::Core)
target_compile_definitions(test_locale PRIVATE GYROSPHERE_EXE="$<TARGET_FILE:gyrosphere>")
add_dependencies(test_locale gyrosphere)

# cmake --install and the Debian package, validated like a distribution would.
add_test(NAME install COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install_check.py ${CMAKE_BINARY_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 600)

# The monkey test: random real input on the whole window, 3D view included (see its header;
# GYRO_MONKEY_SEED, GYRO_MONKEY_SECONDS, GYRO_MONKEY_EPISODE). About 60 s.
gyro_add_window_test(test_monkey TIMEOUT 400)

# The window fits a small screen: started on a virtual display, the window with its frame (as the
# window manager draws it) lies on the screen; without a window manager at 1024x700, with openbox
# (which frames and places it) at 1024x700 and 1366x768.
if(XVFB_RUN)
  add_test(NAME window_small_screen COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x700x24"
    ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/small_screen_check.py $<TARGET_FILE:gyrosphere> 1024x700)
  set_tests_properties(window_small_screen PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  foreach(screen 1024x700 1366x768)
    add_test(NAME window_small_screen_openbox_${screen} COMMAND ${XVFB_RUN} -a -s "-screen 0 ${screen}x24"
      ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/small_screen_check.py $<TARGET_FILE:gyrosphere> ${screen} --wm openbox)
    set_tests_properties(window_small_screen_openbox_${screen} PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  endforeach()
endif()

# The timeline in the window, 3D view included: scrubbing, held keys (xdotool), branches, events.
gyro_add_window_test(test_scrub)
# Recording a video: ffprobe checks of what --video and File > Record Video write (3D view: xvfb-run).
gyro_add_window_test(test_video TIMEOUT 400)

# Each export of the 3D view against an X screenshot of the same instant (xvfb-run: GL).
gyro_add_window_test(test_exports)
# Qt3D's OpenGL renderer reads its frames back the other way round from its RHI renderer: one
# lossless export and the 3D picture through it.
if(XVFB_RUN)
  add_test(NAME test_exports_opengl COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:test_exports>
           "recordedFrameIsTheScreen:png 3d" savedPictureIsTheScreen)
  set_tests_properties(test_exports_opengl PROPERTIES TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT3D_RENDERER=opengl")
endif()

# Presentation mode's text and lines at 1920x1080, measured (xvfb-run: the 3D view needs GL).
gyro_add_window_test(test_presentation)

# Controller scripts in the window: a failing and a too slow script stopped with their traceback in
# a dialog and the status line, the window answering meanwhile; a session's script run once agreed.
if(TARGET gyrosphere_script)
  gyro_add_window_test(test_scriptwindow TIMEOUT 120)
  if(TARGET test_scriptwindow)
    target_link_libraries(test_scriptwindow PRIVATE gyrosphere_app)
  endif()
endif()

# The README and docs/: every relative link resolves; the README stays short.
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links_check.py ${CMAKE_SOURCE_DIR})

# docs/reference/ is what the program prints (--help, --list-params): `cmake --build build --target
# reference` writes it again; this test fails while a committed page differs.
add_custom_target(reference
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/reference.py $<TARGET_FILE:gyrosphere> ${CMAKE_SOURCE_DIR}/docs/reference
  DEPENDS gyrosphere VERBATIM)
add_test(NAME reference_docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/reference.py
  $<TARGET_FILE:gyrosphere> ${CMAKE_SOURCE_DIR}/docs/reference --check)

# Every #include "..." of the sources stays within the layers of docs/dev/architecture.md (the
# include paths stop a folder from finding a header of a folder it does not link, but not "../").
add_test(NAME include_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_check.py ${CMAKE_SOURCE_DIR})
add_test(NAME include_check_refuses COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_check.py --self-test)
set_tests_properties(include_check include_check_refuses PROPERTIES TIMEOUT 60)

# The machine failing around the program: no display (exit 2), an ffmpeg that writes no whole
# file or makes no progress (exit 4, stand-ins on PATH), --figures of a long run in bounded
# memory. xvfb-run: the video rows record the window.
gyro_add_window_test(test_failures)

# docs/MODEL.md is the physics contract that comments and docs cite ("MODEL.md section 4"); where the
# shared contract lies beside the project, the copy must be that contract, to the byte.
set(GYRO_SHARED_MODEL ${CMAKE_SOURCE_DIR}/../shared/MODEL.md)
if(EXISTS ${GYRO_SHARED_MODEL})
  add_test(NAME model_contract_copy COMMAND ${CMAKE_COMMAND} -E compare_files ${GYRO_SHARED_MODEL} ${CMAKE_SOURCE_DIR}/docs/MODEL.md)
endif()

# Labels: `ctest -L fast -j2` runs every test that needs no display, root, ffmpeg or install
# (under a minute on 2 cores); `window` the tests under a virtual X display; `slow` the long ones.
set(GYRO_FAST_TESTS fuzz_corpus test_kinematics test_parameters test_case1 test_contact test_pendulum test_steppers
    test_simulation test_properties test_ledger test_precession test_timeline test_control test_goal test_cli test_files test_sampleplan
    test_windowlibrary test_sweep test_gui test_statusline test_instruments test_translation test_sessionformat test_locale
    include_check include_check_refuses doc_links reference_docs model_contract_copy)
set(GYRO_WINDOW_TESTS test_gui3d test_scenepaths test_goaltool translations window_small_screen window_small_screen_openbox_1024x700
    window_small_screen_openbox_1366x768 test_scrub test_video test_exports test_exports_opengl test_failures
    test_presentation test_monkey test_scriptwindow)
set(GYRO_SLOW_TESTS test_monkey install test_replay contract)
# `sanitizer`: what scripts/test runs in build-asan (GYRO_ASAN), built by the target
# sanitizer_tests. There test_cli runs in two parts (tests/qtest_part.py), so that its functions
# share the two cores with the other tests, and three of its functions are left to the Release
# run: each runs the program for tens of thousands of steps (a sweep of twelve 20,000-step runs
# interrupted and resumed; 30,000 changes 1e-9 s apart; seven runs until the guard against
# unbounded runs stops them), which under the sanitizers take 7 to 25 times as long as in Release
# (43, 43 and 36 s against 2.3, 5.9 and 1.5 s, the sanitizer figures on a busy machine). What
# they try is tried under the sanitizers on short runs too: the guard by test_simulation, a
# resumed sweep and a stop by a signal by sweepRefusesAnotherSweepsFolder and
# signalRemovesPartialFiles.
if(GYRO_ASAN)
  set(GYRO_CLI_RELEASE_ONLY interruptedSweepResumes changesTooCloseTogetherAreNamed unboundedRunsStop)
  list(JOIN GYRO_CLI_RELEASE_ONLY "," leave)
  foreach(part 1 2)
    add_test(NAME test_cli_${part}of2 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/qtest_part.py
      $<TARGET_FILE:test_cli> ${part} 2 --leave ${leave})
    set_tests_properties(test_cli_${part}of2 PROPERTIES ENVIRONMENT "${GYRO_TEST_ENVIRONMENT}" TIMEOUT ${GYRO_TEST_TIMEOUT})
  endforeach()
  set(GYRO_SANITIZER_TESTS test_kinematics test_parameters test_case1 test_contact test_pendulum test_steppers
      test_simulation test_files test_cli_1of2 test_cli_2of2 fuzz_corpus)
  add_custom_target(sanitizer_tests)
  add_dependencies(sanitizer_tests test_kinematics test_parameters test_case1 test_contact test_pendulum test_steppers
                   test_simulation test_files test_cli fuzz_corpus)
endif()
# CTest starts the costliest tests first (seconds, as measured on 2 cores), so that a long test
# does not start last; a build that has run its tests orders them by its own measurements.
set(GYRO_TEST_COSTS test_monkey 60 test_video 46 test_gui3d 35 test_failures 24 test_exports 22 test_replay 20
    install 17 test_presentation 14 test_gui 8 test_scrub 6 test_scenepaths 6
    test_cli_1of2 13 test_cli_2of2 12 test_steppers 11 test_contact 10 test_simulation 9)
while(GYRO_TEST_COSTS)
  list(POP_FRONT GYRO_TEST_COSTS test cost)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES COST ${cost})
  endif()
endwhile()
foreach(label fast window slow sanitizer)
  string(TOUPPER ${label} upper)
  foreach(test IN LISTS GYRO_${upper}_TESTS)
    if(TEST ${test})
      set_property(TEST ${test} APPEND PROPERTY LABELS ${label})
    endif()
  endforeach()
endforeach()
