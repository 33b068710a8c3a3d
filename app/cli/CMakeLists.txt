# The command line, the headless runner and sweeps: Qt Core only, static in the program. Figures
# and the window are reached through the window's library (windowlibrary.h).
add_library(gyrosphere_app STATIC cli.cpp headless.cpp sweep.cpp sweepplan.cpp sweepfolder.cpp joblist.cpp
  sweepmerge.cpp runstats.cpp runsummary.cpp pluginlibrary.cpp windowlibrary.cpp scriptlibrary.cpp videooptions.cpp)
target_link_libraries(gyrosphere_app PUBLIC gyrosphere_files ${CMAKE_DL_LIBS})
set_target_properties(gyrosphere_app PROPERTIES UNITY_BUILD ON)
target_compile_definitions(gyrosphere_app PRIVATE GYRO_WINDOW_LIBRARY_INSTALLED="${GYRO_INSTALL_BIN_TO_LIB}"
  GYRO_WINDOW_LIBRARY_BUILD="${GYRO_BUILD_BIN_TO_LIB}")
gyro_expose_headers(gyrosphere_app)
