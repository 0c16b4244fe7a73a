"""The link to the autopilot: HIL MAVLink frames, the dialect, the MAVSDK ground station."""
