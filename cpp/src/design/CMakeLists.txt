target_sources(harmonav_core PRIVATE
  encoding.cpp
  problem.cpp
  training.cpp)
