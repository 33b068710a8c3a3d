# libgyrosphere-script.so: the embedded Python interpreter that runs controller scripts, loaded by
# the program with dlopen when a script is used (app/cli/scriptlibrary.h), so that a run without
# one loads no Python. It shares the module's observation code (python/observation.h).
add_library(gyrosphere_script MODULE scriptentry.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../observation.cpp)
target_link_libraries(gyrosphere_script PRIVATE pybind11::embed gyrosphere_core)
# The command line's headers (the entry points' types), never its code.
target_include_directories(gyrosphere_script PRIVATE $<TARGET_PROPERTY:gyrosphere_app,INTERFACE_INCLUDE_DIRECTORIES>
  ${CMAKE_BINARY_DIR}/include/python)
set_target_properties(gyrosphere_script PROPERTIES OUTPUT_NAME gyrosphere-script PREFIX lib AUTOMOC OFF
  CXX_VISIBILITY_PRESET hidden)
target_compile_definitions(gyrosphere_script PRIVATE QT_NO_KEYWORDS GYRO_PYTHON_EXECUTABLE="${GYRO_PYTHON}")
install(TARGETS gyrosphere_script LIBRARY DESTINATION ${GYRO_INSTALL_PRIVATE_LIBDIR})
add_dependencies(gyrosphere gyrosphere_script)  # building the program builds it, as its window
set_target_properties(gyrosphere_script PROPERTIES INSTALL_RPATH "$ORIGIN")
