target_sources(harmonav_core PRIVATE membership.cpp ts_system.cpp export.cpp fis_import.cpp)
