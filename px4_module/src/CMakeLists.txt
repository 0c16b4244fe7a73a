# Entry point for PX4's out-of-tree build:
#   make px4_sitl_default EXTERNAL_MODULES_LOCATION=<this repo>/px4_module
# PX4 (CMakeLists.txt, "external modules") runs add_subdirectory(<location>/src) and then
# add_subdirectory(<location>/src/<entry>) for each entry of this list.
set(config_module_list_external
	modules/ftppc_control
	PARENT_SCOPE
	)
