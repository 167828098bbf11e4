target_sources(harmonav_core PRIVATE pipeline.cpp camera.cpp planner.cpp image_limits.cpp)
