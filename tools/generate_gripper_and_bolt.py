#!/usr/bin/env python3
"""Generate the gripper and the screwing parts for srsplan's physics world (issue 11).

What this writes (every number below is written once, here; the URDFs carry them to the C++ side)
-------------------------------------------------------------------------------------------------
* ``meshes/gripper_2f85/urdf/gripper_2f85.urdf`` and ``meshes/gripper_2f85/meshes/{palm,finger}.stl``:
  a parallel two-finger gripper with the Robotiq 2F-85's stroke (85 mm), grip force (20-235 N), closing
  speed (20-150 mm/s) and mass (0.925 kg) from its datasheet (Robotiq 2F-85 & 2F-140 instruction
  manual, specifications). The geometry is ours, not Robotiq's: a box palm and two box fingers moving on
  prismatic joints along the palm's x axis, each with a flat pad on its inner face. The right finger
  mimics the left one (multiplier 1), which the physics world turns into a gear constraint.
  Mass split (our assumption, not a datasheet figure): palm 0.825 kg, each finger with its pad 0.050 kg;
  inertia tensors are those of solid boxes of the collision size.
* ``meshes/m6_bolt/urdf/m6_bolt.urdf`` and ``meshes/m6_bolt/meshes/{bolt,plate}.stl``: an ISO 4017
  M6 x 20 hex bolt (head across flats s = 10 mm, across corners e = 11.05 mm, head height k = 4 mm,
  shank d = 6 mm; ISO 4017 / ISO 4032 tables) and a 10 mm steel fixture plate with an M6 tapped hole
  (ISO 262 coarse pitch 1 mm; minor diameter 4.917 mm, drawn as a round hole of that diameter). Mass
  from steel at 7850 kg/m^3 (hex prism head plus cylindrical shank).
  The URDF's joints are the thread: the bolt slides along the hole axis (prismatic) and turns about it
  (revolute); the physics world couples the two by the scenario's pitch. The collision of the head is
  a cylinder of the head's inscribed radius s/2 (the flats touch it, which is where a parallel gripper
  grips a hex), the plate's is four boxes around an 8 mm square opening (the shank never touches the
  thread flanks: the helical joint carries the bolt).

Frames
------
Gripper: ``gripper_base`` is the flange frame (z along the flange normal, away from the arm); the pads'
centre, the tool centre point, is the fixed link ``gripper_tcp``. Finger joint q = 0 is fully open
(85 mm between the pads), q = 42.5 mm closed (pads touching).
Parts: ``plate`` is the hole frame H: origin on the plate's top face at the hole's centre, z up out of
the plate. ``bolt`` has its origin on the head's bearing face (underside), z along the bolt towards the
head; at q = 0 that face is BOLT_START_HEIGHT above the plate.

Meshes are binary STL, deterministic (coordinates rounded to 1e-6 m, no time stamps).

Usage::

    python3 tools/generate_gripper_and_bolt.py [--root DIR]

``--root`` is the repository's meshes/ folder (default: resolved relative to this script).
Python 3 standard library only.
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate_iiwa14_meshes import _clean, stl_bytes  # noqa: E402

# ---------------------------------------------------------------------------------------------------
# Gripper (Robotiq 2F-85 datasheet figures where stated, the rest ours)
# ---------------------------------------------------------------------------------------------------
STROKE = 0.085                 # m, datasheet: 85 mm between the pads when open
GRIP_FORCE_MAX = 235.0         # N, datasheet: 20-235 N
CLOSING_SPEED_MAX = 0.150      # m/s, datasheet: 20-150 mm/s
GRIPPER_MASS = 0.925           # kg, datasheet
FINGER_MASS = 0.050            # kg each, our assumption (finger and pad)
PALM_MASS = GRIPPER_MASS - 2 * FINGER_MASS
PALM_SIZE = (0.140, 0.060, 0.100)      # x, y, z (m), ours; palm from z = 0 to 0.100
PAD_SIZE = (0.004, 0.022, 0.008)       # pad on the finger's inner face (x thickness, y width, z height)
TCP_Z = 0.150                          # pad centre beyond the flange (m)
# Finger body from the palm to the pad's far edge (the finger ends flush with its pad).
FINGER_SIZE = (0.012, 0.022, TCP_Z + PAD_SIZE[2] / 2 - PALM_SIZE[2])

# ---------------------------------------------------------------------------------------------------
# ISO 4017 M6 x 20 bolt and the fixture plate
# ---------------------------------------------------------------------------------------------------
HEAD_S = 0.010                 # across flats (m)
HEAD_K = 0.004                 # head height (m)
SHANK_D = 0.006                # nominal diameter (m)
SHANK_L = 0.020                # length under the head (m)
STEEL_DENSITY = 7850.0         # kg/m^3
BOLT_START_HEIGHT = 0.008      # bearing face above the plate at q = 0 (m)
CARRIER_MASS = 0.001           # kg, the prismatic link between plate and bolt (a tiny sphere collider)
CARRIER_RADIUS = 0.001         # m
PLATE_SIZE = (0.080, 0.080, 0.010)
PLATE_OPENING = 0.008          # square collision opening (m)
PLATE_MINOR_D = 0.004917       # ISO 262 M6 internal thread minor diameter (m), the mesh's hole
HOLE_SEGMENTS = 32


def box_mesh(center, size):
    cx, cy, cz = center
    hx, hy, hz = size[0] / 2, size[1] / 2, size[2] / 2
    v = [(_clean(cx + sx * hx), _clean(cy + sy * hy), _clean(cz + sz * hz))
         for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    # index = 4*(sx>0) + 2*(sy>0) + (sz>0); faces counter-clockwise seen from outside
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return v, tris


def prism_mesh(polygon, z0, z1):
    """Closed prism over a convex counter-clockwise polygon (x, y) from z0 to z1."""
    n = len(polygon)
    v = [(_clean(x), _clean(y), _clean(z0)) for x, y in polygon]
    v += [(_clean(x), _clean(y), _clean(z1)) for x, y in polygon]
    tris = []
    for i in range(1, n - 1):
        tris.append((0, i + 1, i))              # bottom, facing -z
        tris.append((n, n + i, n + i + 1))      # top, facing +z
    for i in range(n):
        j = (i + 1) % n
        tris += [(i, j, n + j), (i, n + j, n + i)]
    return v, tris


def merge(*meshes):
    verts, tris = [], []
    for v, t in meshes:
        off = len(verts)
        verts += v
        tris += [(a + off, b + off, c + off) for a, b, c in t]
    return verts, tris


def circle(radius, segments, phase=0.0):
    return [(radius * math.cos(phase + 2 * math.pi * i / segments),
             radius * math.sin(phase + 2 * math.pi * i / segments)) for i in range(segments)]


def plate_with_hole_mesh():
    """Plate from z = -thickness to 0 with a round hole of the minor diameter: the top and bottom faces
    are strips between the hole's circle and the square outline sampled along the same directions (a
    multiple of 4 segments, so the square's corners are samples and the outline is exact)."""
    n = HOLE_SEGMENTS
    hx, hy, t = PLATE_SIZE[0] / 2, PLATE_SIZE[1] / 2, PLATE_SIZE[2]
    inner = circle(PLATE_MINOR_D / 2, n, math.pi / 4)
    outer = []
    for i in range(n):
        a = math.pi / 4 + 2 * math.pi * i / n
        c, s = math.cos(a), math.sin(a)
        k = min(hx / abs(c) if abs(c) > 1e-12 else 1e9, hy / abs(s) if abs(s) > 1e-12 else 1e9)
        outer.append((k * c, k * s))
    v = []
    for z in (0.0, -t):
        v += [(_clean(x), _clean(y), _clean(z)) for x, y in outer]
        v += [(_clean(x), _clean(y), _clean(z)) for x, y in inner]
    o_top, i_top, o_bot, i_bot = 0, n, 2 * n, 3 * n
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris += [(i_top + i, o_top + i, o_top + j), (i_top + i, o_top + j, i_top + j)]      # top +z
        tris += [(i_bot + i, o_bot + j, o_bot + i), (i_bot + i, i_bot + j, o_bot + j)]      # bottom -z
        tris += [(o_top + i, o_bot + i, o_bot + j), (o_top + i, o_bot + j, o_top + j)]      # outer wall
        tris += [(i_top + i, i_top + j, i_bot + j), (i_top + i, i_bot + j, i_bot + i)]      # hole wall
    return v, tris


def box_inertia(m, size):
    x, y, z = size
    return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)


def f(x):
    return ("%.9g" % x)


def xyz(p):
    return " ".join(f(c) for c in p)


def inertial_xml(mass, com, diag):
    return ('    <inertial>\n      <origin xyz="%s" rpy="0 0 0"/>\n      <mass value="%s"/>\n'
            '      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>\n    </inertial>\n'
            % (xyz(com), f(mass), f(diag[0]), f(diag[1]), f(diag[2])))


def box_collision(center, size):
    return ('    <collision>\n      <origin xyz="%s" rpy="0 0 0"/>\n'
            '      <geometry><box size="%s"/></geometry>\n    </collision>\n' % (xyz(center), xyz(size)))


def cylinder_collision(center, radius, length):
    return ('    <collision>\n      <origin xyz="%s" rpy="0 0 0"/>\n'
            '      <geometry><cylinder radius="%s" length="%s"/></geometry>\n    </collision>\n'
            % (xyz(center), f(radius), f(length)))


def mesh_visual(uri):
    return ('    <visual>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
            '      <geometry><mesh filename="%s"/></geometry>\n    </visual>\n' % uri)


def gripper(root):
    mesh_dir = os.path.join(root, "gripper_2f85", "meshes")
    urdf_dir = os.path.join(root, "gripper_2f85", "urdf")
    os.makedirs(mesh_dir, exist_ok=True)
    os.makedirs(urdf_dir, exist_ok=True)
    palm_c = (0.0, 0.0, PALM_SIZE[2] / 2)
    # Left finger frame at q = 0: its pad's inner face at x = -STROKE / 2; the finger moves along +x.
    # In the finger frame the pad's inner face is at x = 0, the pad and body extend to -x.
    pad_c = (-PAD_SIZE[0] / 2, 0.0, TCP_Z)
    body_c = (-PAD_SIZE[0] - FINGER_SIZE[0] / 2, 0.0, PALM_SIZE[2] + FINGER_SIZE[2] / 2)
    files = {
        "palm.stl": box_mesh(palm_c, PALM_SIZE),
        "finger.stl": merge(box_mesh(body_c, FINGER_SIZE), box_mesh(pad_c, PAD_SIZE)),
    }
    for name, (v, t) in files.items():
        with open(os.path.join(mesh_dir, name), "wb") as out:
            out.write(stl_bytes(v, t, "srsplan gripper_2f85 %s, tools/generate_gripper_and_bolt.py" % name))
    # Finger COM: the mass-weighted centre of body and pad (same density).
    vb = FINGER_SIZE[0] * FINGER_SIZE[1] * FINGER_SIZE[2]
    vp = PAD_SIZE[0] * PAD_SIZE[1] * PAD_SIZE[2]
    com = tuple((vb * b + vp * p) / (vb + vp) for b, p in zip(body_c, pad_c))
    fi = box_inertia(FINGER_MASS, (FINGER_SIZE[0] + PAD_SIZE[0], FINGER_SIZE[1], FINGER_SIZE[2]))
    s = ['<?xml version="1.0"?>\n',
         '<!-- Generated by tools/generate_gripper_and_bolt.py: do not edit; see the script for the sources\n'
         '     (Robotiq 2F-85 datasheet: stroke %g m, grip force up to %g N, closing speed up to %g m/s,\n'
         '     mass %g kg; the geometry and the mass split are ours). -->\n'
         % (STROKE, GRIP_FORCE_MAX, CLOSING_SPEED_MAX, GRIPPER_MASS),
         '<robot name="gripper_2f85">\n',
         '  <link name="gripper_base">\n', inertial_xml(PALM_MASS, palm_c, box_inertia(PALM_MASS, PALM_SIZE)),
         mesh_visual("../meshes/palm.stl"), box_collision(palm_c, PALM_SIZE), '  </link>\n']
    for side, sign in (("left", 1.0), ("right", -1.0)):
        # The right finger is the left one turned by pi about z (its +x points to -x of the palm).
        rpy = "0 0 0" if sign > 0 else "0 0 3.14159265358979"
        s.append('  <joint name="finger_%s_joint" type="prismatic">\n'
                 '    <parent link="gripper_base"/>\n    <child link="finger_%s"/>\n'
                 '    <origin xyz="%s 0 0" rpy="%s"/>\n    <axis xyz="1 0 0"/>\n'
                 '    <limit lower="0" upper="%s" velocity="%s" effort="%s"/>\n'
                 % (side, side, f(-sign * STROKE / 2), rpy, f(STROKE / 2), f(CLOSING_SPEED_MAX),
                    f(GRIP_FORCE_MAX)))
        if sign < 0:
            s.append('    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>\n')
        s.append('  </joint>\n')
        s += ['  <link name="finger_%s">\n' % side, inertial_xml(FINGER_MASS, com, fi),
              mesh_visual("../meshes/finger.stl"), box_collision(body_c, FINGER_SIZE),
              box_collision(pad_c, PAD_SIZE), '  </link>\n']
    s += ['  <joint name="gripper_tcp_joint" type="fixed">\n    <parent link="gripper_base"/>\n'
          '    <child link="gripper_tcp"/>\n    <origin xyz="0 0 %s" rpy="0 0 0"/>\n  </joint>\n' % f(TCP_Z),
          '  <link name="gripper_tcp"/>\n', '</robot>\n']
    with open(os.path.join(urdf_dir, "gripper_2f85.urdf"), "w") as out:
        out.write("".join(s))


def bolt(root):
    mesh_dir = os.path.join(root, "m6_bolt", "meshes")
    urdf_dir = os.path.join(root, "m6_bolt", "urdf")
    os.makedirs(mesh_dir, exist_ok=True)
    os.makedirs(urdf_dir, exist_ok=True)
    e = HEAD_S / math.cos(math.pi / 6)          # across corners (11.55 mm for a sharp hexagon)
    hexagon = circle(e / 2, 6)
    shank = circle(SHANK_D / 2, 24)
    bolt_mesh = merge(prism_mesh(hexagon, 0.0, HEAD_K), prism_mesh(shank, -SHANK_L, 0.0))
    with open(os.path.join(mesh_dir, "bolt.stl"), "wb") as out:
        out.write(stl_bytes(*bolt_mesh, "srsplan m6_bolt bolt.stl, tools/generate_gripper_and_bolt.py"))
    with open(os.path.join(mesh_dir, "plate.stl"), "wb") as out:
        out.write(stl_bytes(*plate_with_hole_mesh(), "srsplan m6_bolt plate.stl, tools/generate_gripper_and_bolt.py"))
    v_head = math.sqrt(3) / 2 * HEAD_S * HEAD_S * HEAD_K
    v_shank = math.pi * (SHANK_D / 2) ** 2 * SHANK_L
    m_head, m_shank = STEEL_DENSITY * v_head, STEEL_DENSITY * v_shank
    mass = m_head + m_shank
    z_head, z_shank = HEAD_K / 2, -SHANK_L / 2
    zc = (m_head * z_head + m_shank * z_shank) / mass
    # Head as a cylinder of radius ~ e/2 (hexagonal prism: the same polar moment to 3 %), shank a cylinder.
    r_h = e / 2
    izz = m_head * r_h * r_h / 2 + m_shank * (SHANK_D / 2) ** 2 / 2
    ixx = (m_head * (3 * r_h * r_h + HEAD_K * HEAD_K) / 12 + m_head * (z_head - zc) ** 2 +
           m_shank * (3 * (SHANK_D / 2) ** 2 + SHANK_L * SHANK_L) / 12 + m_shank * (z_shank - zc) ** 2)
    t = PLATE_SIZE[2]
    half_o = PLATE_OPENING / 2
    wx = (PLATE_SIZE[0] - PLATE_OPENING) / 2
    plate_boxes = [((half_o + wx / 2, 0.0, -t / 2), (wx, PLATE_SIZE[1], t)),
                   ((-half_o - wx / 2, 0.0, -t / 2), (wx, PLATE_SIZE[1], t)),
                   ((0.0, half_o + (PLATE_SIZE[1] / 2 - half_o) / 2, -t / 2),
                    (PLATE_OPENING, PLATE_SIZE[1] / 2 - half_o, t)),
                   ((0.0, -half_o - (PLATE_SIZE[1] / 2 - half_o) / 2, -t / 2),
                    (PLATE_OPENING, PLATE_SIZE[1] / 2 - half_o, t))]
    plate_mass = STEEL_DENSITY * (PLATE_SIZE[0] * PLATE_SIZE[1] * t - math.pi * (PLATE_MINOR_D / 2) ** 2 * t)
    ci = 2.0 / 5.0 * CARRIER_MASS * CARRIER_RADIUS ** 2
    s = ['<?xml version="1.0"?>\n',
         '<!-- Generated by tools/generate_gripper_and_bolt.py: do not edit. ISO 4017 M6 x 20 hex bolt (s = %g m,\n'
         '     k = %g m, d = %g m, %.4f kg of steel) in a %g m fixture plate with an M6 tapped hole. The joints are\n'
         '     the thread (slide along and turn about the hole axis); the pitch comes from the scenario. -->\n'
         % (HEAD_S, HEAD_K, SHANK_D, mass, t),
         '<robot name="m6_bolt">\n', '  <link name="plate">\n',
         inertial_xml(plate_mass, (0, 0, -t / 2), box_inertia(plate_mass, PLATE_SIZE)),
         mesh_visual("../meshes/plate.stl")]
    s += [box_collision(c, sz) for c, sz in plate_boxes]
    s += ['  </link>\n',
          '  <joint name="thread_slide" type="prismatic">\n    <parent link="plate"/>\n'
          '    <child link="bolt_carrier"/>\n    <origin xyz="0 0 %s" rpy="0 0 0"/>\n    <axis xyz="0 0 1"/>\n'
          '    <limit lower="%s" upper="%s" velocity="1" effort="1000"/>\n  </joint>\n'
          % (f(BOLT_START_HEIGHT), f(-BOLT_START_HEIGHT), f(SHANK_L)),
          '  <link name="bolt_carrier">\n', inertial_xml(CARRIER_MASS, (0, 0, 0), (ci, ci, ci)),
          '    <collision>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
          '      <geometry><sphere radius="%s"/></geometry>\n    </collision>\n  </link>\n' % f(CARRIER_RADIUS),
          '  <joint name="thread_turn" type="continuous">\n    <parent link="bolt_carrier"/>\n'
          '    <child link="bolt"/>\n    <origin xyz="0 0 0" rpy="0 0 0"/>\n    <axis xyz="0 0 1"/>\n'
          '    <limit velocity="100" effort="1000"/>\n  </joint>\n',
          '  <link name="bolt">\n', inertial_xml(mass, (0, 0, zc), (ixx, ixx, izz)),
          mesh_visual("../meshes/bolt.stl"),
          cylinder_collision((0, 0, HEAD_K / 2), HEAD_S / 2, HEAD_K),
          cylinder_collision((0, 0, -SHANK_L / 2), SHANK_D / 2, SHANK_L), '  </link>\n', '</robot>\n']
    with open(os.path.join(urdf_dir, "m6_bolt.urdf"), "w") as out:
        out.write("".join(s))


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "meshes")))
    args = ap.parse_args(argv)
    gripper(args.root)
    bolt(args.root)
    for d in ("gripper_2f85", "m6_bolt"):
        for sub in ("urdf", "meshes"):
            for name in sorted(os.listdir(os.path.join(args.root, d, sub))):
                path = os.path.join(args.root, d, sub, name)
                print("%-50s %8d bytes" % (os.path.relpath(path), os.path.getsize(path)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
