target_sources(harmonav_core PRIVATE pipeline.cpp camera.cpp planner.cpp floor_appearance.cpp)
