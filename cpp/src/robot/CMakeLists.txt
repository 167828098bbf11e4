target_sources(harmonav_core PRIVATE wheels.cpp odometry.cpp)
