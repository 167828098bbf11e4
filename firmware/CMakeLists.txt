# harmonav robot-base firmware: host-side build and tests.
#
# Used either from the root project (add_subdirectory(firmware), after
# enable_testing()) or on its own (cmake -S firmware -B build; make -C firmware
# test does that). Needs nothing from the rest of the project. Registers:
#
#   firmware.unit.*        host unit tests (gcc/clang, AddressSanitizer + UBSan), incl.
#                          usb_sie: src/usb_pic18.c on a host stand-in of the SFRs
#   firmware.doc_examples  docs/protocol.md hex examples == encoder output
#   firmware.stress_asan   seeded random-frame stream through the parser (ASan)
#   firmware.fuzz          20 s of libFuzzer (clang), fixed seed, tests/corpus
#   firmware.fil           the firmware-in-the-loop bench over its pty
#   firmware.usbip         the USB device code enumerated over USB/IP by the usbip package
#   firmware.sdcc_build    SDCC build of the .hex/.cod (fixture; builds SDCC once)
#   firmware.hex_config    configuration words of that image (PLL, watchdog, ...)
#   firmware.gpsim.*       gpsim runs of that image (need the fixture)
#
# Library target for host code: harmonav_fw_protocol (alias harmonav::fw_protocol).
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(harmonav_firmware C)
  enable_testing()
else()
  enable_language(C)
endif()

find_package(Python3 COMPONENTS Interpreter REQUIRED)
include(CheckCCompilerFlag)

set(HMV_FW_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(HMV_FW_DOCS ${CMAKE_CURRENT_SOURCE_DIR}/../docs)
set(HMV_FW_APP_SOURCES
    ${HMV_FW_DIR}/src/app.c ${HMV_FW_DIR}/src/servo.c ${HMV_FW_DIR}/src/encoder.c
    ${HMV_FW_DIR}/src/cmd_timeout.c)
set(HMV_FW_PROTOCOL_SOURCES ${HMV_FW_DIR}/protocol/hmv_protocol.c)

# The wire protocol as a C library for host code (the C++ and Python sides).
add_library(harmonav_fw_protocol STATIC ${HMV_FW_PROTOCOL_SOURCES})
add_library(harmonav::fw_protocol ALIAS harmonav_fw_protocol)
target_include_directories(harmonav_fw_protocol PUBLIC ${HMV_FW_DIR}/protocol)
set_target_properties(harmonav_fw_protocol PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                      POSITION_INDEPENDENT_CODE ON)

# Sanitizers for the test programs, when the compiler has them.
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=address,undefined)
check_c_compiler_flag("-fsanitize=address,undefined" HMV_FW_HAVE_SANITIZERS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
set(HMV_FW_SAN_FLAGS "")
if(HMV_FW_HAVE_SANITIZERS)
  set(HMV_FW_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
endif()

function(hmv_fw_test_exe name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
  target_include_directories(${name} PRIVATE ${HMV_FW_DIR}/protocol ${HMV_FW_DIR}/src ${HMV_FW_DIR}/tests)
  target_compile_options(${name} PRIVATE -Wall -Wextra ${HMV_FW_SAN_FLAGS})
  target_link_options(${name} PRIVATE ${HMV_FW_SAN_FLAGS})
endfunction()

hmv_fw_test_exe(hmv_fw_test_protocol tests/test_protocol.c ${HMV_FW_PROTOCOL_SOURCES})
hmv_fw_test_exe(hmv_fw_test_servo_encoder_timeout tests/test_servo_encoder_timeout.c
                src/servo.c src/encoder.c src/cmd_timeout.c)
hmv_fw_test_exe(hmv_fw_test_app tests/test_app.c ${HMV_FW_APP_SOURCES} ${HMV_FW_PROTOCOL_SOURCES})
hmv_fw_test_exe(hmv_fw_test_usb tests/test_usb.c src/usb_ctrl.c src/usb_desc.c)
hmv_fw_test_exe(hmv_fw_test_doc_examples tests/test_doc_examples.c ${HMV_FW_PROTOCOL_SOURCES})
hmv_fw_test_exe(hmv_fw_stress_parser tests/stress_parser.c ${HMV_FW_PROTOCOL_SOURCES})
target_compile_options(hmv_fw_stress_parser PRIVATE -O1)

# The PIC USB hardware layer itself, on a host stand-in of the SFRs, against a
# model of the SIE's buffer-descriptor handshake.
set(HMV_FW_HOSTDEV ${CMAKE_CURRENT_BINARY_DIR}/hostdev)
add_custom_command(OUTPUT ${HMV_FW_HOSTDEV}/pic18f4550.h
                   COMMAND ${Python3_EXECUTABLE} ${HMV_FW_DIR}/tools/gen_device.py --host ${HMV_FW_HOSTDEV}
                   DEPENDS ${HMV_FW_DIR}/tools/gen_device.py
                   COMMENT "host stand-in of the PIC18F4550 SFRs")
hmv_fw_test_exe(hmv_fw_test_usb_sie tests/test_usb_sie.c src/usb_pic18.c src/usb_ctrl.c src/usb_desc.c
                ${HMV_FW_HOSTDEV}/pic18f4550.h)
target_include_directories(hmv_fw_test_usb_sie BEFORE PRIVATE ${HMV_FW_HOSTDEV})
set_target_properties(hmv_fw_test_usb_sie PROPERTIES C_STANDARD 11 C_EXTENSIONS ON)

add_test(NAME firmware.unit.protocol COMMAND hmv_fw_test_protocol)
add_test(NAME firmware.unit.servo_encoder_timeout COMMAND hmv_fw_test_servo_encoder_timeout)
add_test(NAME firmware.unit.app COMMAND hmv_fw_test_app)
add_test(NAME firmware.unit.usb COMMAND hmv_fw_test_usb)
add_test(NAME firmware.unit.usb_sie COMMAND hmv_fw_test_usb_sie)
add_test(NAME firmware.doc_examples COMMAND hmv_fw_test_doc_examples ${HMV_FW_DOCS}/protocol.md)
add_test(NAME firmware.stress_asan COMMAND hmv_fw_stress_parser 20240601 1000000)
set_tests_properties(firmware.stress_asan PROPERTIES TIMEOUT 300)

# libFuzzer needs clang; the script builds the target at test time (installing
# clang and its runtime through tools/build-sdcc.sh --test-deps if missing).
add_test(NAME firmware.fuzz
         COMMAND bash ${HMV_FW_DIR}/tests/run_fuzz.sh ${HMV_FW_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fuzz 20 1)
set_tests_properties(firmware.fuzz PROPERTIES TIMEOUT 600)

# Firmware-in-the-loop bench.
add_executable(hmv_fil sim/hmv_fil.c ${HMV_FW_APP_SOURCES} ${HMV_FW_PROTOCOL_SOURCES})
set_target_properties(hmv_fil PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_include_directories(hmv_fil PRIVATE ${HMV_FW_DIR}/protocol ${HMV_FW_DIR}/src)
target_compile_options(hmv_fil PRIVATE -Wall -Wextra)
target_link_libraries(hmv_fil PRIVATE m)
add_test(NAME firmware.fil COMMAND ${Python3_EXECUTABLE} ${HMV_FW_DIR}/sim/test_fil.py $<TARGET_FILE:hmv_fil>)
set_tests_properties(firmware.fil PROPERTIES TIMEOUT 120)

# The firmware's USB device code (control requests, descriptors, request
# handling) as a USB/IP device, enumerated by an independent host (the usbip
# package); the session's capture goes to the build folder.
add_executable(hmv_usbip sim/hmv_usbip.c src/usb_ctrl.c src/usb_desc.c ${HMV_FW_APP_SOURCES} ${HMV_FW_PROTOCOL_SOURCES})
set_target_properties(hmv_usbip PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_include_directories(hmv_usbip PRIVATE ${HMV_FW_DIR}/protocol ${HMV_FW_DIR}/src ${HMV_FW_DIR}/tests)
target_compile_options(hmv_usbip PRIVATE -Wall -Wextra)
add_test(NAME firmware.usbip
         COMMAND ${Python3_EXECUTABLE} ${HMV_FW_DIR}/sim/test_usbip.py $<TARGET_FILE:hmv_usbip>
                 ${CMAKE_CURRENT_BINARY_DIR}/usbip-session.pcapng)
set_tests_properties(firmware.usbip PROPERTIES TIMEOUT 120)

# SDCC build of the real image (builds and caches SDCC on a fresh machine),
# then gpsim on it.
set(HMV_FW_PIC_BUILD ${CMAKE_CURRENT_BINARY_DIR}/pic)
add_test(NAME firmware.sdcc_build COMMAND make -C ${HMV_FW_DIR} BUILD=${HMV_FW_PIC_BUILD})
set_tests_properties(firmware.sdcc_build PROPERTIES TIMEOUT 2400 FIXTURES_SETUP hmv_fw_hex)
add_test(NAME firmware.hex_config
         COMMAND ${Python3_EXECUTABLE} ${HMV_FW_DIR}/tests/check_config.py ${HMV_FW_PIC_BUILD}/harmonav.hex)
set_tests_properties(firmware.hex_config PROPERTIES FIXTURES_REQUIRED hmv_fw_hex)
foreach(t servo encoders uart timeout flood gaps phases reset intlatch)
  add_test(NAME firmware.gpsim.${t}
           COMMAND ${Python3_EXECUTABLE} ${HMV_FW_DIR}/tests/gpsim/test_gpsim.py ${HMV_FW_PIC_BUILD}/harmonav.cod ${t})
  set_tests_properties(firmware.gpsim.${t} PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED hmv_fw_hex)
endforeach()

# Labels for ctest -L: every test "firmware", the simulator runs also "gpsim".
get_property(hmv_fw_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${hmv_fw_tests} PROPERTIES LABELS firmware)
foreach(t servo encoders uart timeout flood gaps phases reset intlatch)
  set_tests_properties(firmware.gpsim.${t} PROPERTIES LABELS "firmware;gpsim")
endforeach()
