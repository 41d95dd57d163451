# The coupler library arrives with the coupled co-simulation (issue 6).
