"""One run: the lockstep loop, the runner that wires it, the log it writes."""
