# ftppc_sitl: the host autopilot. The core's ControlStack behind a
# MAVLink shell: TCP client of the simulator (lockstep on HIL_SENSOR), UDP GCS/API link.
# MAVLink C headers are generated here from px4_module/mavlink/ftppc.xml (which includes
# pymavlink's common.xml) by pymavlink's mavgen: nothing of MAVLink is vendored.
#
# Targets: ftppc_sitl (binary at <build>/ftppc_sitl), libftppc_sitl_embedded.so (the same
# autopilot inside a simulator's process, sitl/sitl_embedded.h), ftppc_sitl_tests (GoogleTest,
# label sitl), ftppc_sitl_bench (lockstep round-trip cost against a real ftppc_sitl).

if(NOT TARGET ftppc_core)
  message(WARNING "sitl.cmake: no ftppc_core target (cmake/core.cmake): ftppc_sitl not built")
  return()
endif()

set(FTPPC_SITL_DIR ${CMAKE_CURRENT_LIST_DIR}/../sitl)
set(FTPPC_MAVLINK_DIR ${CMAKE_CURRENT_LIST_DIR}/../mavlink)
set(FTPPC_MAVLINK_C_DIR ${CMAKE_BINARY_DIR}/mavlink/c)
set(FTPPC_MAVLINK_STAMP ${CMAKE_BINARY_DIR}/mavlink/c.stamp)

add_custom_command(
  OUTPUT ${FTPPC_MAVLINK_STAMP}
  COMMAND ${Python3_EXECUTABLE} ${FTPPC_MAVLINK_DIR}/generate.py --lang C --out ${FTPPC_MAVLINK_C_DIR}
          --stamp ${FTPPC_MAVLINK_STAMP}
  DEPENDS ${FTPPC_MAVLINK_DIR}/ftppc.xml ${FTPPC_MAVLINK_DIR}/generate.py
  COMMENT "mavgen: MAVLink C headers from ftppc.xml"
  VERBATIM)
add_custom_target(ftppc_mavlink_c DEPENDS ${FTPPC_MAVLINK_STAMP})

set(FTPPC_SITL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Werror)

# Everything but main(): shared by the binary and its unit tests.
add_library(ftppc_sitl_shell STATIC
  ${FTPPC_SITL_DIR}/links.cpp
  ${FTPPC_SITL_DIR}/sim_bridge.cpp
  ${FTPPC_SITL_DIR}/gcs_server.cpp
  ${FTPPC_SITL_DIR}/gcs_signing.cpp
  ${FTPPC_SITL_DIR}/sitl_params.cpp
  ${FTPPC_SITL_DIR}/sitl_options.cpp
  ${FTPPC_SITL_DIR}/sitl_loop.cpp)
add_dependencies(ftppc_sitl_shell ftppc_mavlink_c)
# SYSTEM: the generated headers are not warning-free under -Wall.
target_include_directories(ftppc_sitl_shell SYSTEM PUBLIC ${FTPPC_MAVLINK_C_DIR})
target_include_directories(ftppc_sitl_shell PUBLIC ${FTPPC_SITL_DIR})
target_link_libraries(ftppc_sitl_shell PUBLIC ftppc_core ftppc_fault_injection)
target_compile_options(ftppc_sitl_shell PRIVATE ${FTPPC_SITL_WARNINGS})

# Position-independent, so that the shared library below can take the same objects.
set_target_properties(ftppc_sitl_shell ftppc_core ftppc_fault_injection PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ftppc_sitl_embedded SHARED ${FTPPC_SITL_DIR}/sitl_embedded.cpp)
target_link_libraries(ftppc_sitl_embedded PRIVATE ftppc_sitl_shell)
target_compile_options(ftppc_sitl_embedded PRIVATE ${FTPPC_SITL_WARNINGS})
# Only the C API is exported: the core's symbols stay inside the library.
set_target_properties(ftppc_sitl_embedded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_executable(ftppc_sitl ${FTPPC_SITL_DIR}/main.cpp)
target_link_libraries(ftppc_sitl PRIVATE ftppc_sitl_shell)
target_compile_options(ftppc_sitl PRIVATE ${FTPPC_SITL_WARNINGS})
set_target_properties(ftppc_sitl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

file(GLOB FTPPC_SITL_TESTS CONFIGURE_DEPENDS ${FTPPC_SITL_DIR}/*_test.cpp)
if(FTPPC_SITL_TESTS)
  include(GoogleTest)
  # sitl_embedded.cpp too: its test drives the C API the shared library exports.
  add_executable(ftppc_sitl_tests ${FTPPC_SITL_TESTS} ${FTPPC_SITL_DIR}/sitl_embedded.cpp)
  target_link_libraries(ftppc_sitl_tests PRIVATE ftppc_sitl_shell GTest::gtest GTest::gtest_main)
  target_compile_options(ftppc_sitl_tests PRIVATE -Wall -Wextra -Wshadow -Werror)
  gtest_discover_tests(ftppc_sitl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sitl)
endif()

if(EXISTS ${FTPPC_SITL_DIR}/bench/sitl_bench.cpp)
  add_executable(ftppc_sitl_bench ${FTPPC_SITL_DIR}/bench/sitl_bench.cpp)
  target_link_libraries(ftppc_sitl_bench PRIVATE ftppc_sitl_shell)
  target_compile_options(ftppc_sitl_bench PRIVATE ${FTPPC_SITL_WARNINGS})
  set_target_properties(ftppc_sitl_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
