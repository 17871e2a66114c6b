"""Python side of ardrone_tools: run supervision, experiment plots."""
