"""The headless session that wires nlu, planner and sim2d, and the REPL, replay and CLI that drive it."""
