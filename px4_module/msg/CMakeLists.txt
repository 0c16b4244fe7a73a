# uORB messages of this external module set (PX4 reads this through
# EXTERNAL_MODULES_LOCATION, msg/CMakeLists.txt: config_msg_list_external).
# Copied into a PX4 tree instead: put FtppcStatus.msg into PX4's msg/ and add it to the
# msg_files list of PX4's msg/CMakeLists.txt.
set(config_msg_list_external
	FtppcStatus.msg
	PARENT_SCOPE
	)
