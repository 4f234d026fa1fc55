"""Body-fixed X-Y-Z Euler angles: spacetime's Ball and Free joint coordinates (JointType in
Core/Model/ModelDescription.h), and the maps from their derivatives to the angular velocities
OpenSim (BallJoint, FreeJoint: angular velocity in the parent frame) and Pinocchio (free flyer:
angular velocity in the child frame) use as generalized speeds. Used by the cross-check scripts.

With R = Rx(a) Ry(b) Rz(c) and angles' derivatives qd = (a', b', c'):
  angular velocity in the parent frame  w_P = W qd,  W = [e_x, Rx e_y, Rx Ry e_z]
  in the child frame                    w_C = R^T w_P = E qd,  E = R^T W
Both maps are exact (no differences), and so are their time derivatives, which the accelerations
need (w' = W qdd + W' qd).
"""
import math

import numpy as np

E_X, E_Y, E_Z = np.eye(3)


def rotation(axis, angle):
    """The rotation matrix about coordinate axis `axis` (0, 1, 2) by `angle`."""
    c, s = math.cos(angle), math.sin(angle)
    i, j, k = axis, (axis + 1) % 3, (axis + 2) % 3
    R = np.zeros((3, 3))
    R[i, i] = 1
    R[j, j], R[j, k] = c, -s
    R[k, j], R[k, k] = s, c
    return R


def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def body_xyz(angles):
    """R = Rx(a) Ry(b) Rz(c)."""
    return rotation(0, angles[0]) @ rotation(1, angles[1]) @ rotation(2, angles[2])


def parent_frame_rates(angles, rates):
    """(W, W'): angular velocity in the parent frame = W qd, and W's time derivative."""
    Rx, Ry = rotation(0, angles[0]), rotation(1, angles[1])
    dRx = rates[0] * Rx @ skew(E_X)  # d/dt Rx(a) = a' Rx [e_x]
    dRy = rates[1] * Ry @ skew(E_Y)
    W = np.column_stack([E_X, Rx @ E_Y, Rx @ Ry @ E_Z])
    dW = np.column_stack([np.zeros(3), dRx @ E_Y, (dRx @ Ry + Rx @ dRy) @ E_Z])
    return W, dW


def child_frame_rates(angles, rates):
    """(E, E'): angular velocity in the child frame = E qd, and E's time derivative."""
    R = body_xyz(angles)
    W, dW = parent_frame_rates(angles, rates)
    w_child = R.T @ W @ np.asarray(rates, dtype=float)
    # d/dt R^T = -[w_child] R^T
    return R.T @ W, R.T @ dW - skew(w_child) @ R.T @ W
