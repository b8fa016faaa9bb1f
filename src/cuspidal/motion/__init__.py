"""Paths in the joint space: certified bounds on det J along a path, lifts of
section paths to the joint space, and the nonsingular posture changes around a
cusp.
"""
