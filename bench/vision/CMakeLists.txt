# Algorithm 2 and the image planner on rendered frames.
add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE harmonav::core)
