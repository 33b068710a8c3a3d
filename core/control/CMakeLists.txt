# The motor's controllers behind one interface that the model calls (controller.h), one file
# each, and their list (controllers.h). Eigen only. Part of libgyrosphere-core.so.
add_library(gyrosphere_control OBJECT controllers.cpp none.cpp impulse.cpp feedback.cpp baseline.cpp goal.cpp path.cpp offsetestimate.cpp)
set_target_properties(gyrosphere_control PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD ON)
target_link_libraries(gyrosphere_control PUBLIC Eigen3::Eigen)
gyro_expose_headers(gyrosphere_control)
