"""The tests' own kinematics of a URDF chain, independent of srsplan's C++: the URDF read with
ElementTree, and forward kinematics as a product of exponentials (Lynch & Park, Modern Robotics,
Eq. 4.14): T(q) = exp([S1] q1) ... exp([Sn] qn) M, with each joint's screw axis S_i = (w_i, -w_i x p_i)
taken from the chain at q = 0 (w_i its axis and p_i its origin in the base frame) and M the tip at q = 0.
"""

import math
import xml.etree.ElementTree as ET

import numpy as np


def _rpy(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def _origin(element):
    T = np.eye(4)
    o = element.find("origin")
    if o is not None:
        T[:3, 3] = [float(v) for v in o.get("xyz", "0 0 0").split()]
        T[:3, :3] = _rpy([float(v) for v in o.get("rpy", "0 0 0").split()])
    return T


def _hat(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def screw_exp(w, v, theta):
    """exp([S] theta) for a unit rotation axis w and v = -w x p (Modern Robotics, Prop. 3.25)."""
    W = _hat(w)
    R = np.eye(3) + math.sin(theta) * W + (1 - math.cos(theta)) * W @ W
    G = np.eye(3) * theta + (1 - math.cos(theta)) * W + (theta - math.sin(theta)) * W @ W
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = G @ v
    return T


class Chain:
    """The movable joints from the URDF's root to `tip`, read with ElementTree."""

    def __init__(self, urdf_path, tip):
        root = ET.parse(urdf_path).getroot()
        by_child = {j.find("child").get("link"): j for j in root.findall("joint")}
        chain = []
        link = tip
        while link in by_child:
            j = by_child[link]
            chain.append(j)
            link = j.find("parent").get("link")
        chain.reverse()
        self.base = link
        self.names, self.lower, self.upper = [], [], []
        self.axes, self.points, self.M_joint = [], [], []
        T = np.eye(4)
        for j in chain:
            T = T @ _origin(j)
            if j.get("type") == "fixed":
                continue
            axis = np.array([float(v) for v in j.find("axis").get("xyz").split()])
            w = T[:3, :3] @ (axis / np.linalg.norm(axis))
            self.names.append(j.get("name"))
            lim = j.find("limit")
            self.lower.append(float(lim.get("lower")))
            self.upper.append(float(lim.get("upper")))
            self.axes.append(w)
            self.points.append(T[:3, 3].copy())
            self.M_joint.append(T.copy())
        self.M = T  # the tip at q = 0
        self.lower, self.upper = np.array(self.lower), np.array(self.upper)

    def screws(self):
        return [(w, -np.cross(w, p)) for w, p in zip(self.axes, self.points)]

    def fk(self, q):
        """The tip pose in the base frame at q (4x4)."""
        T = np.eye(4)
        for (w, v), qi in zip(self.screws(), q):
            T = T @ screw_exp(w, v, qi)
        return T @ self.M

    def joint_frame(self, q, i):
        """The frame of joint i (0-based) at q: the body it moves, in the base frame."""
        T = np.eye(4)
        for (w, v), qi in list(zip(self.screws(), q))[: i + 1]:
            T = T @ screw_exp(w, v, qi)
        return T @ self.M_joint[i]

    def sample(self, rng, count):
        return rng.uniform(self.lower, self.upper, size=(count, len(self.names)))


def rotation_angle(Ra, Rb):
    """The angle of Ra^T Rb (rad)."""
    c = (np.trace(Ra.T @ Rb) - 1) / 2
    return math.acos(max(-1.0, min(1.0, c)))


def numeric_jacobian(chain, q, h=1e-6):
    """6 x n by central differences of chain.fk: linear velocity of the tip origin and the angular
    velocity from dR R^T, both in the base frame."""
    n = len(q)
    J = np.zeros((6, n))
    for i in range(n):
        dq = np.zeros(n)
        dq[i] = h
        Tp, Tm = chain.fk(q + dq), chain.fk(q - dq)
        J[:3, i] = (Tp[:3, 3] - Tm[:3, 3]) / (2 * h)
        dR = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h)
        W = dR @ chain.fk(q)[:3, :3].T
        J[3:, i] = [W[2, 1], W[0, 2], W[1, 0]]
    return J
