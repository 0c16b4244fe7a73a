# The fault-injection part the shells use (src/modules/ftppc_control/fault_injection/):
# decoding MAV_CMD_INJECT_FAILURE for the servos, the FTC_FLT_* sizes and the stage that
# applies a fault between the controller and the actuators. A static library and its
# GoogleTest suite (one *_test.cpp beside each part). The control-law core does not link
# it; the closed-loop test support and the bench put it between the stack and the plant.
include(GoogleTest)

set(FTPPC_FAULT_DIR ${FTPPC_MODULE_DIR}/fault_injection)
file(GLOB FTPPC_FAULT_SOURCES CONFIGURE_DEPENDS ${FTPPC_FAULT_DIR}/*.cpp)
list(FILTER FTPPC_FAULT_SOURCES EXCLUDE REGEX "_test\\.cpp$")
file(GLOB FTPPC_FAULT_TESTS CONFIGURE_DEPENDS ${FTPPC_FAULT_DIR}/*_test.cpp)

add_library(ftppc_fault_injection STATIC ${FTPPC_FAULT_SOURCES})
target_include_directories(ftppc_fault_injection PUBLIC ${FTPPC_FAULT_DIR})
# Its parameter rows and the math it uses are the core's headers (never the other way).
target_link_libraries(ftppc_fault_injection PUBLIC ftppc_core)
# The same promises as the core: it runs in the control path of both shells.
target_compile_options(ftppc_fault_injection PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
set_target_properties(ftppc_fault_injection PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(ftppc_fault_injection_tests ${FTPPC_FAULT_TESTS})
target_link_libraries(ftppc_fault_injection_tests PRIVATE ftppc_fault_injection GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_fault_injection_tests PRIVATE -Wall -Wextra -Wshadow -Werror)
gtest_discover_tests(ftppc_fault_injection_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fault_injection)

add_test(NAME fault_injection.no_heap_no_exceptions_no_rtti
         COMMAND sh -c "set -e; syms=$(${CMAKE_NM} -C \"$1\"); if echo \"$syms\" | grep -E ' U .*(operator new|operator delete|__cxa_|__gxx_personality|typeinfo|malloc|calloc|realloc|free$)'; then exit 1; fi"
                 sh $<TARGET_FILE:ftppc_fault_injection>)
set_tests_properties(fault_injection.no_heap_no_exceptions_no_rtti PROPERTIES LABELS fault_injection)
