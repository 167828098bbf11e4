target_sources(harmonav_core PRIVATE
  problem.cpp
  test_functions.cpp
  thread_pool.cpp
  run.cpp
  harmony_search.cpp
  genetic.cpp
  pso.cpp)
