#!/usr/bin/env python3
"""Writes the IK fuzz target's seed corpus (tests/fuzz/corpus/ik): 16 little-endian doubles per file, laid
out as tests/fuzz/ik_fuzzer.cpp reads them (position, quaternion wxyz, seed q1..q7, position and rotation
tolerance). Reachable targets come from the forward kinematics of seeded random joints inside the iiwa's
limits (its DH parameters, as tests/test_support.h writes them); the rest are the inputs a fuzzer should
start from: NaN, infinities, huge values, a zero quaternion, zero and negative tolerances, targets out of
reach. Deterministic (seed 17). Usage: tools/make_ik_fuzz_corpus.py [OUT_DIR]"""
import math
import os
import random
import struct
import sys

D = [0.36, 0.0, 0.42, 0.0, 0.40, 0.0, 0.126]
ALPHA = [-math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, math.pi / 2, 0.0]
LIMITS_DEG = [170, 120, 170, 120, 170, 120, 175]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def fk(q):
    t = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    for i in range(7):
        ct, st = math.cos(q[i]), math.sin(q[i])
        ca, sa = math.cos(ALPHA[i]), math.sin(ALPHA[i])
        a = [[ct, -st * ca, st * sa, 0.0], [st, ct * ca, -ct * sa, 0.0], [0.0, sa, ca, D[i]], [0.0, 0.0, 0.0, 1.0]]
        t = matmul(t, a)
    return t


def quaternion(r):
    # Shepperd's method: w, x, y, z of a rotation matrix.
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        return [0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s]
    i = max(range(3), key=lambda k: r[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + r[i][i] - r[j][j] - r[k][k]) * 2
    q = [0.0] * 4
    q[0] = (r[k][j] - r[j][k]) / s
    q[1 + i] = 0.25 * s
    q[1 + j] = (r[j][i] + r[i][j]) / s
    q[1 + k] = (r[k][i] + r[i][k]) / s
    return q


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "tests", "fuzz", "corpus", "ik")
    os.makedirs(out, exist_ok=True)
    rng = random.Random(17)
    seeds = {}
    for n in range(24):
        q = [rng.uniform(-math.radians(l), math.radians(l)) for l in LIMITS_DEG]
        t = fk(q)
        pose = [t[0][3], t[1][3], t[2][3]] + quaternion([row[:3] for row in t[:3]])
        seed = [0.0] * 7 if n % 3 == 0 else [rng.uniform(-math.radians(l), math.radians(l)) for l in LIMITS_DEG]
        tol = [1e-6, 1e-6] if n % 4 else [1e-3, 1e-2]
        seeds["reachable_%02d" % n] = pose + seed + tol
    base = seeds["reachable_01"]
    nan, inf = float("nan"), float("inf")
    edits = {
        "nan_position": {0: nan},
        "inf_position": {2: inf},
        "huge_position": {0: 1e300, 1: -1e300},
        "far_position": {0: 3.0},
        "zero_quaternion": {3: 0.0, 4: 0.0, 5: 0.0, 6: 0.0},
        "nan_quaternion": {4: nan},
        "huge_quaternion": {3: 1e300, 5: 1e300},
        "nan_seed": {9: nan},
        "huge_seed": {7: 1e300, 13: -1e300},
        "zero_tolerance": {14: 0.0, 15: 0.0},
        "negative_tolerance": {14: -1e-6},
        "nan_tolerance": {15: nan},
        "huge_tolerance": {14: 1e300, 15: 1e300},
        "denormal_tolerance": {14: 5e-324, 15: 5e-324},
    }
    for name, edit in edits.items():
        v = list(base)
        for i, x in edit.items():
            v[i] = x
        seeds[name] = v
    for name, v in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(struct.pack("<16d", *v))
    print("wrote %d inputs to %s" % (len(seeds), out))


if __name__ == "__main__":
    main()
