"""The autopilot process the harness starts, and its CPU placement."""
