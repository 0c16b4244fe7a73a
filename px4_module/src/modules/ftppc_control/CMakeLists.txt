############################################################################
# ftppc_control: PX4 shell around the PX4-free controller core in core/.
# Works both copied into PX4's src/modules/ (CONFIG_MODULES_FTPPC_CONTROL=y) and through
# EXTERNAL_MODULES_LOCATION (px4_module/src/CMakeLists.txt). The core and the
# fault-injection part are listed here, not copied: core/ and fault_injection/ travel with
# this directory.
############################################################################

# Every source of the core and of the fault-injection part (their *_test.cpp files are
# host-only). Without the Kconfig option FTPPC_CONTROL_BASELINES (a flight build) the
# module carries pidftppc alone: no baseline controllers, no fault injection, and only
# module.yaml's parameters. In tree the board's Kconfig decides; out of tree
# (EXTERNAL_MODULES_LOCATION, where PX4 reads no Kconfig of the module) the CMake option
# FTPPC_CONTROL_BASELINES does, on by default as that is the SITL and research path.
if(DEFINED CONFIG_MODULES_FTPPC_CONTROL)
	set(FTPPC_WITH_BASELINES ${CONFIG_FTPPC_CONTROL_BASELINES})
else()
	option(FTPPC_CONTROL_BASELINES "ftppc_control: research baselines and fault injection" ON)
	set(FTPPC_WITH_BASELINES ${FTPPC_CONTROL_BASELINES})
endif()
set(FTPPC_MODULE_CONFIG module.yaml)
set(FTPPC_YAMLS ${CMAKE_CURRENT_SOURCE_DIR}/module.yaml)
if(FTPPC_WITH_BASELINES)
	set(FTPPC_BASELINES 1)
	file(GLOB FTPPC_CORE_SRCS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection/*.cpp)
	list(APPEND FTPPC_MODULE_CONFIG module_baselines.yaml)
	list(APPEND FTPPC_YAMLS ${CMAKE_CURRENT_SOURCE_DIR}/module_baselines.yaml)
else()
	set(FTPPC_BASELINES 0)
	file(GLOB FTPPC_CORE_SRCS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
	list(FILTER FTPPC_CORE_SRCS EXCLUDE REGEX "/(bsc|cascade)_controller\\.cpp$")
endif()
list(FILTER FTPPC_CORE_SRCS EXCLUDE REGEX "_test\\.cpp$")

# Through EXTERNAL_MODULES_LOCATION this directory is added before PX4's own libraries
# exist (PX4 CMakeLists.txt, "external modules"); the work queue then arrives at link time.
set(FTPPC_DEPENDS)
if(TARGET px4_work_queue)
	list(APPEND FTPPC_DEPENDS px4_work_queue)
endif()

# The parameter tables and defaults, generated from the yaml files (their one source, which
# PX4's own parameter generation reads too) into this module's build directory.
set(FTPPC_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FTPPC_PARAMS_HEADER ${FTPPC_GENERATED_DIR}/ftppc_params.hpp)
if(PYTHON_EXECUTABLE)
	set(FTPPC_PYTHON ${PYTHON_EXECUTABLE})
else()
	find_package(Python3 REQUIRED COMPONENTS Interpreter)
	set(FTPPC_PYTHON ${Python3_EXECUTABLE})
endif()
add_custom_command(
	OUTPUT ${FTPPC_PARAMS_HEADER}
	COMMAND ${FTPPC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/generate_params.py
		--module-yaml ${FTPPC_YAMLS} --out ${FTPPC_PARAMS_HEADER}
	DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generate_params.py ${FTPPC_YAMLS}
	COMMENT "ftppc_control: parameter tables from the module's yaml"
	VERBATIM)
add_custom_target(ftppc_control_params DEPENDS ${FTPPC_PARAMS_HEADER})
list(APPEND FTPPC_DEPENDS ftppc_control_params)

px4_add_module(
	MODULE modules__ftppc_control
	MAIN ftppc_control
	COMPILE_FLAGS
		-DFTPPC_BASELINES=${FTPPC_BASELINES}
	SRCS
		FtppcControl.cpp
		FtppcControl.hpp
		ftppc_shell_mapping.cpp
		ftppc_shell_mapping.hpp
		${FTPPC_CORE_SRCS}
		${FTPPC_PARAMS_HEADER}
	INCLUDES
		${FTPPC_GENERATED_DIR}
		${CMAKE_CURRENT_SOURCE_DIR}/core
	MODULE_CONFIG
		${FTPPC_MODULE_CONFIG}
	DEPENDS
		${FTPPC_DEPENDS}
	)

# PX4 with failure_injection_manager (v1.18 on): the module applies its failure_injection
# topic through PX4's helper library instead of answering MAV_CMD_INJECT_FAILURE itself.
if(CONFIG_MODULES_FAILURE_INJECTION_MANAGER)
	target_link_libraries(modules__ftppc_control PRIVATE failure_injection)
endif()
