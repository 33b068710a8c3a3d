# The window, 3D view, plots, sliders and the paced simulation thread. Each folder is an object
# library; gyrosphere_ui, static, is all of them, linked into the window's library (app/window)
# and the window's tests.
add_library(gyrosphere_ui_qt INTERFACE)  # what every part of the window is built with
target_link_libraries(gyrosphere_ui_qt INTERFACE gyrosphere_files Qt6::Widgets Qt6::Svg Qt6::OpenGL Qt6::3DCore
  Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic QCustomPlotQt6::QCustomPlotQt6)

# The headers nearly every part of the window parses: Qt Widgets, QCustomPlot's one header of
# 7,000 lines over them, and Eigen. Parsed once for the whole window, in this precompiled
# header that every part takes (5-6 s of a window file's 8-9 s compile otherwise).
add_library(gyrosphere_ui_pch OBJECT pch.cpp)
set_target_properties(gyrosphere_ui_pch PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(gyrosphere_ui_pch PRIVATE gyrosphere_ui_qt)
target_precompile_headers(gyrosphere_ui_pch PRIVATE <QtWidgets> <qcustomplot.h> <Eigen/Core> <Eigen/Geometry>
  <functional> <map> <memory> <optional> <string> <vector>)

# gyro_add_ui_part(NAME SOURCES... USES PARTS...): the folder's object library gyrosphere_ui_NAME,
# built with what the window needs and the headers of the parts it uses.
function(gyro_add_ui_part name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "USES")
  add_library(gyrosphere_ui_${name} OBJECT ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(gyrosphere_ui_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ON)  # in the window's library
  target_link_libraries(gyrosphere_ui_${name} PUBLIC gyrosphere_ui_qt)
  foreach(part IN LISTS arg_USES)
    target_link_libraries(gyrosphere_ui_${name} PUBLIC gyrosphere_ui_${part})
  endforeach()
  gyro_expose_headers(gyrosphere_ui_${name})
  target_precompile_headers(gyrosphere_ui_${name} REUSE_FROM gyrosphere_ui_pch)
  target_compile_options(gyrosphere_ui_${name} PRIVATE -Winvalid-pch)
endfunction()

set(GYRO_UI_PARTS simulation widgets scene timeline plots recording window)
foreach(part IN LISTS GYRO_UI_PARTS)
  add_subdirectory(${part})
endforeach()

add_library(gyrosphere_ui STATIC)
foreach(part IN LISTS GYRO_UI_PARTS)
  target_link_libraries(gyrosphere_ui PUBLIC gyrosphere_ui_${part})
endforeach()
set_target_properties(gyrosphere_ui PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the window's library
qt_add_resources(gyrosphere_ui "icons" PREFIX "/icons" BASE ${CMAKE_SOURCE_DIR}/resources/icons
  FILES ${CMAKE_SOURCE_DIR}/resources/icons/gyrosphere.svg)
include(${CMAKE_SOURCE_DIR}/cmake/translations.cmake)
set(GYRO_LUPDATE_ARGS ${GYRO_LUPDATE_ARGS} PARENT_SCOPE)  # the translation test runs lupdate as the build does
