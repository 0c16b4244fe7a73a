# libftc_plant_stepper.so: the harness's per-step plant side (plant_stepper/plant_stepper.h),
# loaded by ftc_hil with ctypes beside the jsbsim module, whose JSBSim it calls. MAVLink from
# the headers sitl.cmake generates from ftppc.xml (ids, lengths, CRC extras: one source).
# The arithmetic must be the harness's to the bit: no contraction into FMAs, no fast-math.

if(NOT TARGET ftppc_mavlink_c)
  message(WARNING "plant_stepper.cmake: no ftppc_mavlink_c target (cmake/sitl.cmake): plant stepper not built")
  return()
endif()

set(FTC_STEPPER_DIR ${CMAKE_CURRENT_LIST_DIR}/../plant_stepper)
add_library(ftc_plant_stepper SHARED ${FTC_STEPPER_DIR}/plant_stepper.cpp)
add_dependencies(ftc_plant_stepper ftppc_mavlink_c)
target_include_directories(ftc_plant_stepper SYSTEM PRIVATE ${FTPPC_MAVLINK_C_DIR})
target_include_directories(ftc_plant_stepper PUBLIC ${FTC_STEPPER_DIR})
target_include_directories(ftc_plant_stepper PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../sitl)   # ftppc_sitl::MavlinkFramer
target_compile_options(ftc_plant_stepper PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror -ffp-contract=off
                       -fno-fast-math)
target_link_libraries(ftc_plant_stepper PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(ftc_plant_stepper PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
