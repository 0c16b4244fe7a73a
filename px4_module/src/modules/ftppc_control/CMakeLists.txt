############################################################################
# ftppc_control: PX4 shell around the PX4-free controller core in core/.
# Works both copied into PX4's src/modules/ (CONFIG_MODULES_FTPPC_CONTROL=y) and through
# EXTERNAL_MODULES_LOCATION (px4_module/src/CMakeLists.txt). The core and the
# fault-injection part are listed here, not copied: core/ and fault_injection/ travel with
# this directory.
############################################################################

# Every source of the core and of the fault-injection part (their *_test.cpp files are
# host-only).
file(GLOB FTPPC_CORE_SRCS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fault_injection/*.cpp)
list(FILTER FTPPC_CORE_SRCS EXCLUDE REGEX "_test\\.cpp$")

# Through EXTERNAL_MODULES_LOCATION this directory is added before PX4's own libraries
# exist (PX4 CMakeLists.txt, "external modules"); the work queue then arrives at link time.
set(FTPPC_DEPENDS)
if(TARGET px4_work_queue)
	list(APPEND FTPPC_DEPENDS px4_work_queue)
endif()

px4_add_module(
	MODULE modules__ftppc_control
	MAIN ftppc_control
	SRCS
		FtppcControl.cpp
		FtppcControl.hpp
		ftppc_shell_mapping.cpp
		ftppc_shell_mapping.hpp
		${FTPPC_CORE_SRCS}
	MODULE_CONFIG
		module.yaml
	DEPENDS
		${FTPPC_DEPENDS}
	)
