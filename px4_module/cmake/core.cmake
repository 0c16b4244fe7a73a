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

# The parameter tables and defaults, generated from module.yaml (their one source) into
# the build tree, as PX4's build generates its parameters: nothing generated is checked in.
set(FTPPC_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(FTPPC_PARAMS_HEADER ${FTPPC_GENERATED_DIR}/ftppc_params.hpp)
add_custom_command(
  OUTPUT ${FTPPC_PARAMS_HEADER}
  COMMAND ${Python3_EXECUTABLE} ${FTPPC_MODULE_DIR}/generate_params.py
          --module-yaml ${FTPPC_MODULE_DIR}/module.yaml --out ${FTPPC_PARAMS_HEADER}
  DEPENDS ${FTPPC_MODULE_DIR}/generate_params.py ${FTPPC_MODULE_DIR}/module.yaml
  COMMENT "generate_params.py: parameter tables from module.yaml"
  VERBATIM)
add_custom_target(ftppc_params_generated DEPENDS ${FTPPC_PARAMS_HEADER})

add_library(ftppc_core STATIC ${FTPPC_CORE_SOURCES} ${FTPPC_PARAMS_HEADER})
add_dependencies(ftppc_core ftppc_params_generated)
target_include_directories(ftppc_core PUBLIC ${FTPPC_CORE_DIR} ${FTPPC_GENERATED_DIR})
target_compile_options(ftppc_core PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
set_target_properties(ftppc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Host-only test support (not part of the core): the reduced plant and the closed-loop run
# that the core tests, the experiments and the bench fly; the run puts the fault stage
# between the stack and the plant, as a shell does.
set(FTPPC_TEST_SUPPORT_DIR ${CMAKE_CURRENT_LIST_DIR}/../test_support)
add_library(ftppc_test_support STATIC ${FTPPC_TEST_SUPPORT_DIR}/closed_loop_run.cpp)
target_include_directories(ftppc_test_support PUBLIC ${FTPPC_TEST_SUPPORT_DIR})
target_link_libraries(ftppc_test_support PUBLIC ftppc_core ftppc_fault_injection)
target_compile_options(ftppc_test_support PRIVATE -Wall -Wextra -Wshadow -Werror)

add_executable(ftppc_core_tests ${FTPPC_CORE_TESTS})
target_link_libraries(ftppc_core_tests PRIVATE ftppc_test_support GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_core_tests PRIVATE -Wall -Wextra -Wshadow -Werror)
gtest_discover_tests(ftppc_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Bench: runs ControlStack::update over a recorded-like sequence (ftc_hil.bench.core).
set(FTPPC_BENCH_SOURCE ${CMAKE_CURRENT_LIST_DIR}/../bench/core_bench.cpp)
if(EXISTS ${FTPPC_BENCH_SOURCE})
  add_executable(ftppc_core_bench ${FTPPC_BENCH_SOURCE})
  target_link_libraries(ftppc_core_bench PRIVATE ftppc_test_support)
  target_compile_options(ftppc_core_bench PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
endif()

# The no-heap / no-exceptions / no-RTTI promise, checked on the library itself: it must not
# reference an allocator, the C++ exception runtime or typeinfo (fails with the symbols).
add_test(NAME core.no_heap_no_exceptions_no_rtti
         COMMAND sh -c "set -e; syms=$(${CMAKE_NM} -C \"$1\"); if echo \"$syms\" | grep -E ' U .*(operator new|operator delete|__cxa_|__gxx_personality|typeinfo|malloc|calloc|realloc|free$)'; then exit 1; fi"
                 sh $<TARGET_FILE:ftppc_core>)
set_tests_properties(core.no_heap_no_exceptions_no_rtti PROPERTIES LABELS core)

# Experiments (`make experiments`): the open choices of DESIGN.md section 5, measured on the
# reduced plant; each asserts what the choice rests on. Built with everything, so they
# compile with every change, but run only on request (about 2.6 s, longer than every unit
# test together).
add_executable(ftppc_experiments ${CMAKE_CURRENT_LIST_DIR}/../experiments/open_choices.cpp)
target_link_libraries(ftppc_experiments PRIVATE ftppc_test_support GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_experiments PRIVATE -Wall -Wextra -Wshadow -Werror)
set_target_properties(ftppc_experiments PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The longest function in core/ stays under 60 lines, as PX4's RateControl keeps its
# update small (tools/check_function_length.py prints the longest and fails above the limit).
add_test(NAME core.function_length
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/../tools/check_function_length.py
                 --max-lines 59 ${FTPPC_CORE_DIR})
set_tests_properties(core.function_length PROPERTIES LABELS core)
