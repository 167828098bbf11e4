target_sources(harmonav_core PRIVATE serial_link.cpp)
