# C++ benchmarks (HARMONAV_BUILD_BENCH=ON); see docs/benchmarks.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

add_executable(bench_fuzzy_vs_fuzzylite core/fuzzy_vs_fuzzylite.cpp)
target_link_libraries(bench_fuzzy_vs_fuzzylite PRIVATE harmonav::core PkgConfig::FUZZYLITE)
