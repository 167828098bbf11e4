target_sources(harmonav_core PRIVATE pipeline.cpp pipeline_rows.cpp camera.cpp planner.cpp image_limits.cpp floor_appearance.cpp floor_appearance_rows.cpp)
