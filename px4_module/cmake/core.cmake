# The PX4-free controller core: a static library, its GoogleTest suite (one *_test.cpp
# beside each part) and the bench program. Owned by the core.
include(GoogleTest)

file(GLOB FTPPC_CORE_SOURCES CONFIGURE_DEPENDS ${FTPPC_CORE_DIR}/*.cpp)
list(FILTER FTPPC_CORE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
file(GLOB FTPPC_CORE_TESTS CONFIGURE_DEPENDS ${FTPPC_CORE_DIR}/*_test.cpp)

# What the core promises: C++17, float, no exceptions, no RTTI, no warnings, also under
# PX4's own warning set (px4_standin.cmake compiles it with PX4's exact flags as a test).
set(FTPPC_CORE_WARNINGS -Wall -Wextra -Wpedantic -Wdouble-promotion -Wshadow -Werror
    -Wfloat-equal -Wlogical-op -Wcast-align -Wpointer-arith -Winit-self -Wformat-security
    -Wuninitialized -Wunknown-pragmas -Warray-bounds)

add_library(ftppc_core STATIC ${FTPPC_CORE_SOURCES})
target_include_directories(ftppc_core PUBLIC ${FTPPC_CORE_DIR})
target_compile_options(ftppc_core PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
set_target_properties(ftppc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(ftppc_core_tests ${FTPPC_CORE_TESTS})
# The closed-loop tests put the fault stage between the stack and the plant, as a shell does.
target_link_libraries(ftppc_core_tests PRIVATE ftppc_core ftppc_fault_injection GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_core_tests PRIVATE -Wall -Wextra -Wshadow -Werror)
gtest_discover_tests(ftppc_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Bench: runs ControlStack::update over a recorded-like sequence (ftc_hil.bench.core).
set(FTPPC_BENCH_SOURCE ${CMAKE_CURRENT_LIST_DIR}/../bench/core_bench.cpp)
if(EXISTS ${FTPPC_BENCH_SOURCE})
  add_executable(ftppc_core_bench ${FTPPC_BENCH_SOURCE})
  target_link_libraries(ftppc_core_bench PRIVATE ftppc_core ftppc_fault_injection)
  target_compile_options(ftppc_core_bench PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
endif()

# The no-heap / no-exceptions / no-RTTI promise, checked on the library itself: it must not
# reference an allocator, the C++ exception runtime or typeinfo (fails with the symbols).
add_test(NAME core.no_heap_no_exceptions_no_rtti
         COMMAND sh -c "set -e; syms=$(${CMAKE_NM} -C \"$1\"); if echo \"$syms\" | grep -E ' U .*(operator new|operator delete|__cxa_|__gxx_personality|typeinfo|malloc|calloc|realloc|free$)'; then exit 1; fi"
                 sh $<TARGET_FILE:ftppc_core>)
set_tests_properties(core.no_heap_no_exceptions_no_rtti PROPERTIES LABELS core)

# The longest function in core/ stays under 60 lines, as PX4's RateControl keeps its
# update small (tools/check_function_length.py prints the longest and fails above the limit).
add_test(NAME core.function_length
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/../tools/check_function_length.py
                 --max-lines 59 --exclude "_test\\.cpp$" ${FTPPC_CORE_DIR})
set_tests_properties(core.function_length PROPERTIES LABELS core)
