target_sources(harmonav_core PRIVATE world.cpp render.cpp floor_map.cpp navigator.cpp pilot.cpp robot_platform.cpp robot_setup.cpp defaults.cpp pair_settings.cpp)
