"""Hand-written reference configurations of the tests: the 3DMC environments and schemes."""
