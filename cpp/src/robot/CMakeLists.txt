target_sources(harmonav_core PRIVATE serial_link.cpp servo.cpp)
target_sources(harmonav_core PRIVATE wheels.cpp odometry.cpp)
