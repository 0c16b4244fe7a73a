# Host build of everything in px4_module/ that does not need a PX4 tree:
# the PX4-free core and its unit tests, the host autopilot ftppc_sitl, benchmarks,
# and a compile check of the PX4 shell against a stand-in of PX4's headers.
# PX4 itself never reads this file: it reads src/CMakeLists.txt (EXTERNAL_MODULES_LOCATION)
# or src/modules/ftppc_control/CMakeLists.txt (px4_add_module).
cmake_minimum_required(VERSION 3.16)
project(ftppc LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

enable_testing()
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(FTPPC_MODULE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/modules/ftppc_control)
set(FTPPC_CORE_DIR ${FTPPC_MODULE_DIR}/core)

# Each part owns one cmake file; a part not yet present is skipped.
foreach(part core fault_injection sitl plant_stepper px4_standin fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/${part}.cmake)
  endif()
endforeach()
