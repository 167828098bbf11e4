add_executable(bench_design bench_design.cpp)
target_link_libraries(bench_design PRIVATE harmonav::core)
