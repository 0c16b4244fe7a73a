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

# The research baselines' sources, compiled only with FTPPC_BASELINES=1 (build_options.hpp).
set(FTPPC_BASELINE_SOURCES ${FTPPC_CORE_DIR}/bsc_controller.cpp ${FTPPC_CORE_DIR}/cascade_controller.cpp)

# One core library: its parameter header generated from the module's yaml files (module.yaml,
# and module_baselines.yaml with the baselines; their one source) into the build tree, as
# PX4's build generates its parameters (nothing generated is checked in).
function(ftppc_add_core target baselines)
  set(gen_dir ${CMAKE_BINARY_DIR}/generated/${target})
  set(header ${gen_dir}/ftppc_params.hpp)
  set(yamls ${FTPPC_MODULE_DIR}/module.yaml)
  set(sources ${FTPPC_CORE_SOURCES})
  if(baselines)
    list(APPEND yamls ${FTPPC_MODULE_DIR}/module_baselines.yaml)
    set(define 1)
  else()
    list(REMOVE_ITEM sources ${FTPPC_BASELINE_SOURCES})
    set(define 0)
  endif()
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${Python3_EXECUTABLE} ${FTPPC_MODULE_DIR}/generate_params.py --module-yaml ${yamls} --out ${header}
    DEPENDS ${FTPPC_MODULE_DIR}/generate_params.py ${yamls}
    COMMENT "generate_params.py: the parameter tables of ${target}"
    VERBATIM)
  add_custom_target(${target}_params DEPENDS ${header})
  add_library(${target} STATIC ${sources} ${header})
  add_dependencies(${target} ${target}_params)
  target_include_directories(${target} PUBLIC ${FTPPC_CORE_DIR} ${gen_dir})
  target_compile_definitions(${target} PUBLIC FTPPC_BASELINES=${define})
  target_compile_options(${target} PRIVATE ${FTPPC_CORE_WARNINGS} -fno-exceptions -fno-rtti)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# ftppc_core: every controller, what ftppc_sitl and the harness fly. ftppc_core_flight:
# pidftppc alone, as a PX4 build without the Kconfig option FTPPC_CONTROL_BASELINES carries
# it; built and unit-tested here (label flight) so that the flight build keeps working.
ftppc_add_core(ftppc_core ON)
ftppc_add_core(ftppc_core_flight OFF)
set(FTPPC_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated/ftppc_core)
set(FTPPC_FLIGHT_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated/ftppc_core_flight)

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

# The core's unit tests against the flight build; closed_loop_test.cpp flies the baselines
# and the fault stage, and robustness_test.cpp switches through every controller, which a
# flight build does not have.
set(FTPPC_FLIGHT_TESTS ${FTPPC_CORE_TESTS})
list(REMOVE_ITEM FTPPC_FLIGHT_TESTS ${FTPPC_CORE_DIR}/closed_loop_test.cpp ${FTPPC_CORE_DIR}/robustness_test.cpp)
add_executable(ftppc_core_flight_tests ${FTPPC_FLIGHT_TESTS})
target_include_directories(ftppc_core_flight_tests PRIVATE ${FTPPC_TEST_SUPPORT_DIR})  # reduced_plant.hpp
target_link_libraries(ftppc_core_flight_tests PRIVATE ftppc_core_flight GTest::gtest GTest::gtest_main)
target_compile_options(ftppc_core_flight_tests PRIVATE -Wall -Wextra -Wshadow -Werror)
gtest_discover_tests(ftppc_core_flight_tests TEST_PREFIX flight. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS flight)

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
