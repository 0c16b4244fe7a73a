"""`make bench`: benchmarks of the plant, the core and the HIL loop."""
