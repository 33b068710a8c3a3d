# The physics and the simulation: Eigen and Boost.Odeint only, no Qt. Part of libgyrosphere-core.so.
add_library(gyrosphere_physics OBJECT
  parameters.cpp model.cpp steppers.cpp simulation.cpp session.cpp runsettings.cpp ledger.cpp precession.cpp
  spectrum.cpp timeline.cpp events.cpp figuresamples.cpp)
set_target_properties(gyrosphere_physics PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ON)
target_link_libraries(gyrosphere_physics PUBLIC gyrosphere_control Eigen3::Eigen Boost::headers)
gyro_expose_headers(gyrosphere_physics)
