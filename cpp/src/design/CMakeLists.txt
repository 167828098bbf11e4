target_sources(harmonav_core PRIVATE
  axis.cpp
  encoding.cpp
  problem.cpp
  training.cpp)
