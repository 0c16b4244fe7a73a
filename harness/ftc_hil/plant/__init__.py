"""The plant: JSBSim airframe, trim, the reduced model, sensors, frames."""
