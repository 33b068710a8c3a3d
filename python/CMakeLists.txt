# The Python module gyrosphere (pybind11): a thin binding over the program's own libraries, built
# into build/python (PYTHONPATH=build/python python3 -c "import gyrosphere") and installed into
# the interpreter's package folder (Debian: lib/python3/dist-packages). Built when pybind11 and an
# interpreter with NumPy and its headers are found; configuring says so when they are not.

# A sanitizer's runtime must be loaded first, which an interpreter that imports the module does
# not do: the sanitizer builds leave the module out.
if(GYRO_ASAN OR GYRO_TSAN OR GYRO_FUZZ)
  message(STATUS "Python module gyrosphere not built in a sanitizer build")
  return()
endif()

# The interpreter the module is for: the first python3 on PATH that imports NumPy and has its
# headers (on Debian the system's, whose dist-packages the package installs into), or GYRO_PYTHON.
function(gyro_python_usable result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy, sysconfig, os, sys; sys.exit(not os.path.isfile(os.path.join(sysconfig.get_paths()['include'], 'Python.h')))"
                  RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
  if(NOT code EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(GYRO_PYTHON NAMES python3 VALIDATOR gyro_python_usable
             DOC "The Python interpreter the module gyrosphere is built for (NumPy and the Python headers needed)")
if(GYRO_PYTHON)
  set(PYTHON_EXECUTABLE ${GYRO_PYTHON})
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
if(NOT GYRO_PYTHON OR NOT pybind11_FOUND)
  message(STATUS "Python module gyrosphere not built: it needs pybind11 and a python3 with NumPy and its headers "
                 "(apt-get install pybind11-dev python3-dev python3-numpy)")
  return()
endif()

pybind11_add_module(gyrosphere_python NO_EXTRAS module.cpp parameters.cpp result.cpp simulation.cpp sessions.cpp sweep.cpp
                    observation.cpp env.cpp)
target_link_libraries(gyrosphere_python PRIVATE gyrosphere_app)
set_target_properties(gyrosphere_python PROPERTIES UNITY_BUILD ON OUTPUT_NAME gyrosphere LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
                      AUTOMOC OFF)
# Python's headers name a member `slots`, one of Qt's keywords.
target_compile_definitions(gyrosphere_python PRIVATE QT_NO_KEYWORDS)
# pybind11's headers are most of each file's 9 s compile: parsed once for the module.
target_precompile_headers(gyrosphere_python PRIVATE <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h>
  <Eigen/Core> <Eigen/Geometry>)
# The static command-line library is linked into a shared module.
set_target_properties(gyrosphere_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
gyro_expose_headers(gyrosphere_python)
# The interpreter that runs controller scripts in the program (--controller-script).
add_subdirectory(script)

# Where the interpreter takes packages from under the install prefix: Debian's dist-packages
# (lib/python3/dist-packages, what the .deb holds), else its own platlib.
execute_process(COMMAND ${GYRO_PYTHON} -c "import sysconfig; print('lib/python3/dist-packages' if 'deb_system' in sysconfig.get_scheme_names() else sysconfig.get_path('platlib', vars={'platbase': '.', 'base': '.'}).lstrip('./'))"
                OUTPUT_VARIABLE GYRO_PYTHON_DIR_DEFAULT OUTPUT_STRIP_TRAILING_WHITESPACE)
set(GYRO_INSTALL_PYTHONDIR ${GYRO_PYTHON_DIR_DEFAULT} CACHE STRING "Where the Python module is installed, relative to the prefix")
file(RELATIVE_PATH GYRO_PYTHON_TO_LIB /${GYRO_INSTALL_PYTHONDIR} /${GYRO_INSTALL_PRIVATE_LIBDIR})
set_target_properties(gyrosphere_python PROPERTIES INSTALL_RPATH "$ORIGIN/${GYRO_PYTHON_TO_LIB}")
install(TARGETS gyrosphere_python LIBRARY DESTINATION ${GYRO_INSTALL_PYTHONDIR})
# The module finds the installed presets from its own folder (python3's says nothing of it).
target_compile_definitions(gyrosphere_python PRIVATE GYRO_INSTALL_PYTHONDIR="${GYRO_INSTALL_PYTHONDIR}")
# The Python versions whose ABI the module has, for the package's Suggests (cmake/install.cmake).
math(EXPR next ${PYTHON_VERSION_MINOR}+1)
set(PYTHON_VERSION_MAJOR ${PYTHON_VERSION_MAJOR} PARENT_SCOPE)
set(PYTHON_VERSION_MINOR ${PYTHON_VERSION_MINOR} PARENT_SCOPE)
set(PYTHON_NEXT_MINOR ${next} PARENT_SCOPE)
message(STATUS "Python module gyrosphere: built for ${GYRO_PYTHON}, installed in PREFIX/${GYRO_INSTALL_PYTHONDIR}")

# The module's tests (python/tests), with pytest; `-p no:cacheprovider` leaves no cache in the tree.
if(BUILD_TESTING)
  execute_process(COMMAND ${GYRO_PYTHON} -c "import pytest" RESULT_VARIABLE noPytest OUTPUT_QUIET ERROR_QUIET)
  if(noPytest)
    message(STATUS "pytest not found for ${GYRO_PYTHON}: the Python module's tests are not run (apt-get install python3-pytest)")
  else()
    add_test(NAME python_module COMMAND ${GYRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
             ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_module PROPERTIES TIMEOUT 600 LABELS fast ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GYROSPHERE_EXE=$<TARGET_FILE:gyrosphere>;PYTHONDONTWRITEBYTECODE=1")
  endif()
  # The notebooks of examples/ executed as a lecturer's students would run them, so that they
  # never rot; the executed copies go to the build tree.
  execute_process(COMMAND ${GYRO_PYTHON} -c "import nbconvert, ipykernel, matplotlib" RESULT_VARIABLE noJupyter
                  OUTPUT_QUIET ERROR_QUIET)
  if(noJupyter)
    message(STATUS "nbconvert, ipykernel or matplotlib not found for ${GYRO_PYTHON}: the notebooks are not run "
                   "(apt-get install jupyter-nbconvert python3-ipykernel python3-matplotlib)")
  else()
    add_test(NAME python_notebooks COMMAND ${GYRO_PYTHON} -m nbconvert --to notebook --execute
             --ExecutePreprocessor.timeout=120 --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks
             ${CMAKE_SOURCE_DIR}/examples/lab.ipynb ${CMAKE_SOURCE_DIR}/examples/controller.ipynb)
    set_tests_properties(python_notebooks PROPERTIES TIMEOUT 300 LABELS fast ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PYDEVD_DISABLE_FILE_VALIDATION=1")
  endif()
endif()

# `cmake --build build --target bench_python` prints the module's speed figures beside their
# targets (python/bench/bench_python.py; not a test).
add_custom_target(bench_python COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                  ${GYRO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_python.py DEPENDS gyrosphere_python USES_TERMINAL)
