# The simulated camera: render() against render_reference().
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE harmonav::core)

# The floor-map planner: GridPlanner against the implementation before (kept in the benchmark).
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE harmonav::core)
