"""Numerics only: SI units and radians in and out; imports nothing above numpy, scipy and numba."""
