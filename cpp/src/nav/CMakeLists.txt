target_sources(harmonav_core PRIVATE world.cpp render.cpp floor_map.cpp look.cpp plan.cpp guard.cpp track.cpp navigator.cpp pilot.cpp robot_platform.cpp defaults.cpp pair_settings.cpp)
