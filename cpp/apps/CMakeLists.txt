# Command-line and on-robot executables. Installed into bin/ (under
# scikit-build-core: the virtual environment's bin/, next to `harmonav`).
if(SKBUILD)
  set(HARMONAV_APP_DESTINATION ${SKBUILD_SCRIPTS_DIR})
else()
  set(HARMONAV_APP_DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# harmonav-fil: the firmware-in-the-loop bench (the base's firmware logic on a
# pseudo-terminal with a wheel and encoder model; see docs/firmware.md).
set(_fw ${PROJECT_SOURCE_DIR}/firmware)
add_executable(harmonav-fil ${_fw}/sim/hmv_fil.c ${_fw}/src/app.c ${_fw}/src/servo.c ${_fw}/src/encoder.c
                            ${_fw}/src/cmd_timeout.c ${_fw}/protocol/hmv_protocol.c)
set_target_properties(harmonav-fil PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_include_directories(harmonav-fil PRIVATE ${_fw}/protocol ${_fw}/src)
target_link_libraries(harmonav-fil PRIVATE m)

install(TARGETS harmonav-fil RUNTIME DESTINATION ${HARMONAV_APP_DESTINATION})

# harmonav-navigate: vision-based navigation on the real robot (camera + serial link to the base).
# Its command line is parsed by CLI11 (header only, Debian: libcli11-dev).
find_package(CLI11 2.1 CONFIG QUIET)
if(NOT CLI11_FOUND)
  message(FATAL_ERROR "harmonav-navigate needs CLI11 >= 2.1: apt-get install libcli11-dev")
endif()
add_executable(harmonav-navigate navigate.cpp)
target_link_libraries(harmonav-navigate PRIVATE harmonav::platform nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS harmonav-navigate RUNTIME DESTINATION ${HARMONAV_APP_DESTINATION})
