# The simulated camera: render() against render_reference().
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE harmonav::core)

# The floor-map planner: GridPlanner against the implementation before (kept in the benchmark).
add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE harmonav::core)

# The floor map's integrate, distance update and clearance against the implementation before
# (kept in floor_map_reference.hpp).
add_executable(bench_floor_map bench_floor_map.cpp)
target_link_libraries(bench_floor_map PRIVATE harmonav::core)

# The navigation loop alone on BARN scenes, for a profiler.
add_executable(bench_barn_loop bench_barn_loop.cpp)
target_link_libraries(bench_barn_loop PRIVATE harmonav::core)
