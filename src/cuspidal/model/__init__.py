"""The manipulator and its inverse kinematics: `Manipulator`, the forward
kinematics and Jacobian (paper eq. 2), the IK quartic (eqs. 3-4) and its real
roots for every r3, the lift of a root to a configuration, and the sympy
derivations of both the paper's family (r3 = 0) and the offset family (r3 !=
0).
"""
