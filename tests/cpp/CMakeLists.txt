find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per namespace: tests/cpp/test_<ns>.cpp
function(harmonav_add_test_suite name)
  add_executable(test_${name} ${ARGN})
  target_link_libraries(test_${name} PRIVATE harmonav::core GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE HARMONAV_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(test_${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

harmonav_add_test_suite(fuzzy test_fuzzy.cpp)
harmonav_add_test_suite(control test_control.cpp)
harmonav_add_test_suite(sim test_sim.cpp)
harmonav_add_test_suite(optim test_optim.cpp)
harmonav_add_test_suite(design test_design.cpp)
# replaces the global operator new to count allocations: a binary of its own
harmonav_add_test_suite(allocation test_allocation.cpp)

harmonav_add_test_suite(vision test_vision.cpp)
harmonav_add_test_suite(robot test_robot.cpp)
harmonav_add_test_suite(nav test_nav.cpp)
harmonav_add_test_suite(nav_pair_settings test_pair_settings.cpp)

# the .fis export is read back by fuzzylite (Debian's libfuzzylite-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
target_link_libraries(test_fuzzy PRIVATE PkgConfig::FUZZYLITE)
harmonav_add_test_suite(robot_link test_robot_link.cpp)
target_link_libraries(test_robot_link PRIVATE util)
if(TARGET harmonav-fil)
  target_compile_definitions(test_robot_link PRIVATE HARMONAV_FIL="$<TARGET_FILE:harmonav-fil>")
  add_dependencies(test_robot_link harmonav-fil)
endif()
