"""ftc_hil: JSBSim plant, MAVLink lockstep link, scenarios and judge for the PIDFTPPC controller."""
