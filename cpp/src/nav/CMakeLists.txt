target_sources(harmonav_core PRIVATE world.cpp render.cpp floor_map.cpp look.cpp plan.cpp guard.cpp movers.cpp track.cpp navigator.cpp simulated_platform.cpp stepped_pilot.cpp pilot.cpp robot_setup.cpp defaults.cpp pair_settings.cpp mcap_log.cpp)

# The robot's camera and image-folder frame sources need OpenCV imgcodecs and
# videoio: a library of their own, so that the core (and the Python extension)
# needs OpenCV core and imgproc only.
if(HARMONAV_BUILD_APPS OR HARMONAV_BUILD_TESTS)
  add_library(harmonav_platform STATIC robot_platform.cpp)
  add_library(harmonav::platform ALIAS harmonav_platform)
  target_link_libraries(harmonav_platform PUBLIC harmonav::core OpenCV::imgcodecs OpenCV::videoio
                                          PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(harmonav_platform PRIVATE ${HARMONAV_WARNINGS})
endif()
