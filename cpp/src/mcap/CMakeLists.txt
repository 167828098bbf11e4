# MCAP files with ROS 2 messages (docs/mcap.md).
target_sources(harmonav_core PRIVATE writer.cpp ros2.cpp)
