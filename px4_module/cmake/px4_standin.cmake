# The PX4 shell without a PX4 tree:
#  - ftppc_px4_shell_check: compiles src/modules/ftppc_control/FtppcControl.cpp against the
#    stand-in of PX4's headers in px4_standin/ with PX4's own warning flags (object library,
#    part of the default build, so `make cpp` and `make test` fail when the shell breaks);
#  - ftppc_shell_mapping_test: GoogleTest of the PX4-free mapping the shell applies
#    (attitude set-point -> (mu, alpha, beta), surfaces -> torque, engagement; the fault
#    commands are decoded by the fault-injection part, fault_injection/, with its own tests).
include(GoogleTest)

set(FTPPC_STANDIN_DIR ${CMAKE_CURRENT_LIST_DIR}/../px4_standin)
set(FTPPC_STANDIN_GEN ${CMAKE_BINARY_DIR}/px4_standin_gen)
set(FTPPC_STATUS_MSG ${CMAKE_CURRENT_LIST_DIR}/../msg/FtppcStatus.msg)

add_custom_command(
  OUTPUT ${FTPPC_STANDIN_GEN}/parameters/px4_parameters.hpp ${FTPPC_STANDIN_GEN}/uORB/topics/ftppc_status.h
  COMMAND ${Python3_EXECUTABLE} ${FTPPC_STANDIN_DIR}/generate.py
          --module-yaml ${FTPPC_MODULE_DIR}/module.yaml --msg ${FTPPC_STATUS_MSG} --out ${FTPPC_STANDIN_GEN}
  DEPENDS ${FTPPC_STANDIN_DIR}/generate.py ${FTPPC_MODULE_DIR}/module.yaml ${FTPPC_STATUS_MSG}
  COMMENT "PX4 stand-in: px4_parameters.hpp from module.yaml, ftppc_status.h from FtppcStatus.msg")

# PX4's flags (cmake/px4_add_common_flags.cmake), plus -fno-rtti as on NuttX boards.
set(FTPPC_PX4_FLAGS -Wall -Wextra -Werror -Warray-bounds -Wcast-align -Wdisabled-optimization
    -Wdouble-promotion -Wfloat-equal -Wformat-security -Winit-self -Wlogical-op -Wpointer-arith
    -Wshadow -Wuninitialized -Wunknown-pragmas -Wunused-variable -Wno-missing-field-initializers
    -Wno-unused-parameter -Wformat=1 -Wunused-but-set-variable -Wreorder -fno-exceptions -fno-rtti)

# The shell as PX4 builds it with the Kconfig option FTPPC_CONTROL_BASELINES (the core's
# full parameter header) and without it (_flight: pidftppc alone, no fault injection).
function(ftppc_add_shell_check target core baselines)
  add_library(${target} OBJECT
    ${FTPPC_MODULE_DIR}/FtppcControl.cpp
    ${FTPPC_STANDIN_GEN}/parameters/px4_parameters.hpp
    ${FTPPC_STANDIN_GEN}/uORB/topics/ftppc_status.h)
  target_include_directories(${target} PRIVATE ${FTPPC_STANDIN_DIR}/include ${FTPPC_STANDIN_GEN}
    ${FTPPC_MODULE_DIR} ${FTPPC_CORE_DIR} ${CMAKE_BINARY_DIR}/generated/${core})
  add_dependencies(${target} ${core}_params)
  target_compile_definitions(${target} PRIVATE MODULE_NAME="ftppc_control" FTPPC_BASELINES=${baselines})
  target_compile_options(${target} PRIVATE ${FTPPC_PX4_FLAGS})
endfunction()
ftppc_add_shell_check(ftppc_px4_shell_check ftppc_core 1)
ftppc_add_shell_check(ftppc_px4_shell_check_flight ftppc_core_flight 0)

add_executable(ftppc_shell_mapping_test
  ${FTPPC_MODULE_DIR}/ftppc_shell_mapping.cpp ${FTPPC_MODULE_DIR}/ftppc_shell_mapping_test.cpp)
target_include_directories(ftppc_shell_mapping_test PRIVATE ${FTPPC_MODULE_DIR})
target_link_libraries(ftppc_shell_mapping_test PRIVATE ftppc_core GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_shell_mapping_test PRIVATE -Wall -Wextra -Wshadow -Wdouble-promotion -Werror)
gtest_discover_tests(ftppc_shell_mapping_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS px4_shell)

# The core inside PX4 is compiled with PX4's flags, which are stricter than the core's own
# (-Wfloat-equal, -Wlogical-op, -Wcast-align ...). Checked as a test rather than in the
# default build, so a core change that PX4 would reject fails `make test` with the offending
# line without stopping everyone's build.
# The same sources as the core and fault-injection libraries (cmake/core.cmake and
# cmake/fault_injection.cmake, included before this file).
add_library(ftppc_core_px4_flags_check OBJECT EXCLUDE_FROM_ALL ${FTPPC_CORE_SOURCES} ${FTPPC_FAULT_SOURCES})
target_include_directories(ftppc_core_px4_flags_check PRIVATE ${FTPPC_CORE_DIR} ${FTPPC_GENERATED_DIR})
add_dependencies(ftppc_core_px4_flags_check ftppc_core_params)
target_compile_definitions(ftppc_core_px4_flags_check PRIVATE FTPPC_BASELINES=1)
target_compile_options(ftppc_core_px4_flags_check PRIVATE ${FTPPC_PX4_FLAGS})
add_test(NAME px4_flags.core_compiles
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ftppc_core_px4_flags_check)
set_tests_properties(px4_flags.core_compiles PROPERTIES LABELS px4_shell TIMEOUT 600)
