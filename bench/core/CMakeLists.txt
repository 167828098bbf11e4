# Core benchmarks: fuzzy evaluation against fuzzylite (Debian's libfuzzylite-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

add_executable(bench_fuzzy_vs_fuzzylite fuzzy_vs_fuzzylite.cpp)
target_link_libraries(bench_fuzzy_vs_fuzzylite PRIVATE harmonav::core PkgConfig::FUZZYLITE)

# The closed loop and one design evaluation.
add_executable(bench_loop bench_loop.cpp)
target_link_libraries(bench_loop PRIVATE harmonav::core)
