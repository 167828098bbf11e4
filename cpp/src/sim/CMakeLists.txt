target_sources(harmonav_core PRIVATE plant.cpp reference.cpp simulation.cpp unicycle.cpp)
