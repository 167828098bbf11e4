# The wire protocol: the firmware's own C codec, compiled into the core.
target_sources(harmonav_core PRIVATE protocol.cpp ${PROJECT_SOURCE_DIR}/firmware/protocol/hmv_protocol.c)
set_source_files_properties(${PROJECT_SOURCE_DIR}/firmware/protocol/hmv_protocol.c PROPERTIES LANGUAGE C)
