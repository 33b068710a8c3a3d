# libgyrosphere-files.so: session and parameter-set files (Qt Core's JSON), the presets, shipped
# as such files, and the run's CSV.
add_library(gyrosphere_files SHARED fileio.cpp sessionfile.cpp presets.cpp export.cpp sweeptable.cpp scriptfile.cpp)
target_link_libraries(gyrosphere_files PUBLIC gyrosphere_core Qt6::Core)
target_compile_definitions(gyrosphere_files PUBLIC GYROSPHERE_VERSION="${PROJECT_VERSION}")
qt_add_resources(gyrosphere_files "presets" PREFIX "/presets" BASE ${CMAKE_SOURCE_DIR}/resources/presets
  FILES ${GYRO_PRESET_FILES})
set_target_properties(gyrosphere_files PROPERTIES UNITY_BUILD ON OUTPUT_NAME gyrosphere-files)
gyro_expose_headers(gyrosphere_files)
