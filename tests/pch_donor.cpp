// Compiles the test executables' shared precompiled headers (tests/CMakeLists.txt, gyro_test_pch);
// it has no code of its own.
