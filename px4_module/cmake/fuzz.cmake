# Coverage-guided fuzz targets (libFuzzer, ASan + UBSan), built only by clang with
# -DFTPPC_FUZZ=ON (`make fuzz-ci`, `make fuzz`: build dir build/fuzz):
#  - ftppc_fuzz_mavlink: ftppc_sitl's MAVLink dispatch on both links, from raw bytes;
#  - ftppc_fuzz_core: ControlStack::update with arbitrary inputs and parameters.
# The sources are those of ftppc_sitl_shell and the project libraries it links (core.cmake,
# sitl.cmake), compiled again with the sanitizers and coverage; nothing else of this build is
# needed (its targets carry GCC-only warning flags and are not built here).
option(FTPPC_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT FTPPC_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FTPPC_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
if(NOT TARGET ftppc_sitl_shell)
  message(FATAL_ERROR "fuzz.cmake: needs ftppc_sitl_shell (sitl.cmake)")
endif()

set(FTPPC_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR}/../fuzz)
set(FTPPC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
set(FTPPC_FUZZ_FLAGS -g -O1 -fno-omit-frame-pointer ${FTPPC_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)

# Every project library ftppc_sitl_shell links (the core and whatever else the shell is made
# of), with its sources and include directories: the fuzz build follows the shell's own.
function(ftppc_fuzz_collect target)
  get_target_property(imported ${target} IMPORTED)
  get_target_property(type ${target} TYPE)
  if(imported OR NOT type MATCHES "^(STATIC_LIBRARY|OBJECT_LIBRARY)$" OR target IN_LIST FTPPC_FUZZ_SEEN)
    return()
  endif()
  set(FTPPC_FUZZ_SEEN ${FTPPC_FUZZ_SEEN} ${target} PARENT_SCOPE)
  get_target_property(dir ${target} SOURCE_DIR)
  get_target_property(sources ${target} SOURCES)
  foreach(src ${sources})
    get_filename_component(src ${src} ABSOLUTE BASE_DIR ${dir})
    if(src MATCHES "\\.(c|cc|cpp)$")
      set_property(GLOBAL APPEND PROPERTY FTPPC_FUZZ_SOURCES ${src})
    endif()
  endforeach()
  foreach(prop INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(incs ${target} ${prop})
    if(incs)
      set_property(GLOBAL APPEND PROPERTY FTPPC_FUZZ_INCLUDES ${incs})
    endif()
  endforeach()
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib ${libs})
    if(TARGET ${lib})
      ftppc_fuzz_collect(${lib})
      set(FTPPC_FUZZ_SEEN ${FTPPC_FUZZ_SEEN} PARENT_SCOPE)
    endif()
  endforeach()
endfunction()
ftppc_fuzz_collect(ftppc_sitl_shell)
get_property(FTPPC_FUZZ_SOURCES GLOBAL PROPERTY FTPPC_FUZZ_SOURCES)
get_property(FTPPC_FUZZ_INCLUDES GLOBAL PROPERTY FTPPC_FUZZ_INCLUDES)
list(REMOVE_DUPLICATES FTPPC_FUZZ_SOURCES)
list(REMOVE_DUPLICATES FTPPC_FUZZ_INCLUDES)
list(REMOVE_ITEM FTPPC_FUZZ_INCLUDES ${FTPPC_MAVLINK_C_DIR})  # added as SYSTEM below

add_library(ftppc_fuzz_code OBJECT EXCLUDE_FROM_ALL ${FTPPC_FUZZ_SOURCES})
# The core's generated parameter header and its build options (FTPPC_BASELINES) come with it.
add_dependencies(ftppc_fuzz_code ftppc_mavlink_c ftppc_core_params)
target_compile_definitions(ftppc_fuzz_code PUBLIC $<TARGET_PROPERTY:ftppc_core,INTERFACE_COMPILE_DEFINITIONS>)
target_include_directories(ftppc_fuzz_code PUBLIC ${FTPPC_FUZZ_INCLUDES})
target_include_directories(ftppc_fuzz_code SYSTEM PUBLIC ${FTPPC_MAVLINK_C_DIR})
target_compile_options(ftppc_fuzz_code PUBLIC ${FTPPC_FUZZ_FLAGS})

foreach(target core mavlink)
  add_executable(ftppc_fuzz_${target} EXCLUDE_FROM_ALL ${FTPPC_FUZZ_DIR}/${target}_fuzz.cpp)
  target_link_libraries(ftppc_fuzz_${target} PRIVATE ftppc_fuzz_code)
  target_compile_options(ftppc_fuzz_${target} PRIVATE -Wall -Wextra -Wshadow -Werror)
  target_link_options(ftppc_fuzz_${target} PRIVATE -fsanitize=fuzzer ${FTPPC_FUZZ_SANITIZERS})
  set_target_properties(ftppc_fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
add_custom_target(ftppc_fuzz DEPENDS ftppc_fuzz_core ftppc_fuzz_mavlink)
