target_sources(harmonav_core PRIVATE io.cpp json.cpp cancel.cpp)
