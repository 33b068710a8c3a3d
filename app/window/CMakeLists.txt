# The window's library, libgyrosphere-window.so: the window, --run-for / --screenshot / --video,
# and the figures, behind the entry points of app/cli/windowlibrary.h.
add_library(gyrosphere_window MODULE gui.cpp windowentry.cpp videorun.cpp)
target_link_libraries(gyrosphere_window PRIVATE gyrosphere_ui)
target_precompile_headers(gyrosphere_window REUSE_FROM gyrosphere_ui_pch)  # the window's headers, parsed once
# The command line's headers (its options, exit codes, the entry points' types), never its code.
target_include_directories(gyrosphere_window PRIVATE $<TARGET_PROPERTY:gyrosphere_app,INTERFACE_INCLUDE_DIRECTORIES>)
set_target_properties(gyrosphere_window PROPERTIES OUTPUT_NAME gyrosphere-window PREFIX lib)
