cmake_minimum_required(VERSION 3.25)
project(gyrosphere VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_AUTOMOC ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
include(GNUInstallDirs)
# gyrosphere's own shared libraries are private to it: installed in lib/gyrosphere, found
# through the run path relative to the program ($ORIGIN), never on the system's library path.
set(GYRO_INSTALL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/gyrosphere)
file(RELATIVE_PATH GYRO_INSTALL_BIN_TO_LIB /${CMAKE_INSTALL_BINDIR} /${GYRO_INSTALL_PRIVATE_LIBDIR})
file(RELATIVE_PATH GYRO_BUILD_BIN_TO_LIB ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
add_compile_options(-Wall -Wextra)

# ThreadSanitizer build for the threaded GUI tests: cmake -B build-tsan -DGYRO_TSAN=ON
option(GYRO_TSAN "Build with ThreadSanitizer" OFF)
if(GYRO_TSAN)
  add_compile_options(-fsanitize=thread -g -O1)
  add_link_options(-fsanitize=thread)
endif()

# AddressSanitizer and UBSan build of the core, file and command-line tests (scripts/test runs
# it in build-asan): cmake -B build-asan -DGYRO_ASAN=ON
option(GYRO_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GYRO_ASAN)
  # -g1: line tables for the reports, without the cost of full debug information in the build.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer target of the file readers, with clang (scripts/fuzz):
# cmake -B build-fuzz -DGYRO_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
option(GYRO_FUZZ "Build the fuzz target (clang, libFuzzer, ASan, UBSan)" OFF)
if(GYRO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL PrintSupport Svg 3DCore 3DRender 3DExtras 3DInput 3DLogic Test)
find_package(QCustomPlotQt6 REQUIRED)

# The program is split so that a headless run loads Qt Core alone. Each folder is one target
# with its own CMakeLists.txt (docs/dev/architecture.md draws the layers):
#   core/control   gyrosphere_control  object library: the motor's controllers behind one interface (Eigen)
#   core/physics   gyrosphere_physics  object library: the physics and the simulation (Eigen, odeint; no Qt)
#   core           gyrosphere_core     libgyrosphere-core.so, made of core/physics and core/control
#   core/files     gyrosphere_files    libgyrosphere-files.so: session and parameter files, presets,
#                                      CSV export (Qt Core)
#   app/cli        gyrosphere_app      static, in the program: command line, headless runner, sweeps
#   ui/...         gyrosphere_ui_*     object libraries of the window: simulation thread, widgets,
#                                      3D scene, timeline, plots, recording, main window
#   ui             gyrosphere_ui       static, made of them (Widgets, Qt3D, QCustomPlot)
#   app/window     gyrosphere_window   libgyrosphere-window.so: gyrosphere_ui and its entry points
#                                      (app/cli/windowlibrary.h), loaded with dlopen for a window,
#                                      --screenshot or --figures
#   app            gyrosphere          the program
#   python         gyrosphere_python   the Python module gyrosphere (pybind11) over core/files and app/cli
# core and files are shared libraries so that the program and the window use one copy of them
# (one parameter table, one list of temporary files to remove on a signal).

# A folder's headers are included by their path from the top of the tree ("core/physics/model.h"),
# and a target sees only the folders it links: each folder's include directory in the build tree
# holds a link to that folder alone.
function(gyro_expose_headers target)
  file(RELATIVE_PATH folder ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE "/" "_" name ${folder})
  set(dir ${CMAKE_BINARY_DIR}/include/${name})
  get_filename_component(parent ${dir}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${dir}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${dir})
endfunction()

file(GLOB GYRO_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/resources/presets/*.json)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
# The tests (tests/, and the Python module's in python/tests): `ctest -L fast` for the quick ones
# (see tests/CMakeLists.txt).
option(BUILD_TESTING "Build the tests" ON)
if(BUILD_TESTING)
  enable_testing()
endif()
# The Python module gyrosphere (python/): built when pybind11 and NumPy are found.
add_subdirectory(python)

# cmake --install, the desktop entry, AppStream metadata, icons, the man page and the Debian package.
include(cmake/install.cmake)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
