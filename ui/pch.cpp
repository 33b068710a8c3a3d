// Compiles the window's shared precompiled header (ui/CMakeLists.txt); it has no code of its own.
