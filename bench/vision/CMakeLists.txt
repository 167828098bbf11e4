# Algorithm 2 and the image planner on rendered frames.
add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE harmonav::core)

# The floor appearance model on rendered frames (its time, and a digest of its binary images).
add_executable(bench_floor_appearance bench_floor_appearance.cpp)
target_link_libraries(bench_floor_appearance PRIVATE harmonav::core)
