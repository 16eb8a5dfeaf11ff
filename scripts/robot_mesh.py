#!/usr/bin/env python3
"""Writes a drawing mesh (Wavefront OBJ) for a swarmnav robot model file, from its own numbers.

usage: scripts/robot_mesh.py models/turtlebot3-burger.json models/turtlebot3-burger.obj

The frame is the robot's: x forward, y left, z up, metres, origin on the floor under the axle
centre (where the physics puts the pose). The shape follows the TurtleBot3 Burger's build: a
base box, two waffle plates on four posts, the LDS lidar on top, two wheels and the caster.
Only the wheels, the caster and the overall box come from the model file; the plates and the
lidar are drawing detail inside that box.
"""
import json
import math
import sys


class Mesh:
    def __init__(self):
        self.v, self.n, self.faces = [], [], []  # faces: (group, [(vi, ni), ...])

    def quad_box(self, group, cx, cy, cz, hx, hy, hz):
        # six faces, each with its outward normal
        for axis in range(3):
            for sign in (-1, 1):
                normal = [0.0, 0.0, 0.0]
                normal[axis] = float(sign)
                self.n.append(normal)
                ni = len(self.n)
                u, w = [a for a in range(3) if a != axis]
                corners = []
                for du, dw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = sign
                    p[u], p[w] = du, dw
                    corners.append(p)
                # counter-clockwise seen from outside
                if (sign > 0) != ((axis == 1)):
                    corners.reverse()
                idx = []
                for p in corners:
                    self.v.append([cx + p[0] * hx, cy + p[1] * hy, cz + p[2] * hz])
                    idx.append((len(self.v), ni))
                self.faces.append((group, idx))

    def cylinder(self, group, cx, cy, cz, radius, half, axis, sides=32):
        # axis 'y' (a wheel) or 'z' (the lidar); side quads with smooth normals, two caps
        def point(angle, h):
            c, s = radius * math.cos(angle), radius * math.sin(angle)
            return [cx + c, cy + h, cz + s] if axis == "y" else [cx + c, cy + s, cz + h]

        def normal(angle):
            c, s = math.cos(angle), math.sin(angle)
            return [c, 0.0, s] if axis == "y" else [c, s, 0.0]

        for k in range(sides):
            a0, a1 = 2 * math.pi * k / sides, 2 * math.pi * (k + 1) / sides
            quad = []
            for a, h in ((a0, -half), (a1, -half), (a1, half), (a0, half)):
                self.v.append(point(a, h))
                self.n.append(normal(a))
                quad.append((len(self.v), len(self.n)))
            if axis == "y":
                quad.reverse()
            self.faces.append((group, quad))
        for h in (-half, half):
            cap_normal = [0.0, math.copysign(1.0, h), 0.0] if axis == "y" else [0.0, 0.0, math.copysign(1.0, h)]
            self.n.append(cap_normal)
            ni = len(self.n)
            ring = []
            for k in range(sides):
                self.v.append(point(2 * math.pi * k / sides, h))
                ring.append((len(self.v), ni))
            outward_ccw = (h > 0) == (axis == "z")
            self.faces.append((group, ring if outward_ccw else list(reversed(ring))))

    def sphere(self, group, cx, cy, cz, radius, rings=8, sides=16):
        def at(i, j):
            theta, phi = math.pi * i / rings, 2 * math.pi * j / sides
            d = [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)]
            return [cx + radius * d[0], cy + radius * d[1], cz + radius * d[2]], d

        for i in range(rings):
            for j in range(sides):
                quad = []
                for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)):
                    p, d = at(a, b)
                    self.v.append(p)
                    self.n.append(d)
                    quad.append((len(self.v), len(self.n)))
                self.faces.append((group, quad))

    def write(self, path, header):
        lines = ["# " + line for line in header]
        lines += ["v %.6f %.6f %.6f" % tuple(p) for p in self.v]
        lines += ["vn %.6f %.6f %.6f" % tuple(n) for n in self.n]
        group = None
        for g, idx in self.faces:
            if g != group:
                lines.append("g " + g)
                group = g
            lines.append("f " + " ".join("%d//%d" % vn for vn in idx))
        with open(path, "w") as out:
            out.write("\n".join(lines) + "\n")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    robot = json.load(open(sys.argv[1]))
    ch, wh, ca = robot["chassis"], robot["wheel"], robot["caster"]
    length, width, height, clearance = ch["length"], ch["width"], ch["height"], ch["clearance"]
    x0 = -ch.get("offset", 0.0)  # the base's centre, behind the axle
    radius, wheel_width, track = wh["radius"], wh["width"], wh["track"]
    m = Mesh()
    top = clearance + height
    base_top = clearance + 0.45 * height
    # the base box, two plates on four posts, the lidar: all inside the modelled chassis box
    m.quad_box("chassis", x0, 0, (clearance + base_top) / 2, length / 2, width / 2, (base_top - clearance) / 2)
    lidar_h = 0.2 * height
    plate_z = [base_top + 0.3 * (top - lidar_h - base_top), top - lidar_h]
    for z in plate_z:
        m.quad_box("plates", x0, 0, z - 0.0025, length / 2, width / 2, 0.0025)
    for sx in (-1, 1):
        for sy in (-1, 1):
            m.quad_box("plates", x0 + sx * 0.4 * length, sy * 0.3 * width, (base_top + plate_z[-1]) / 2, 0.004, 0.004,
                       (plate_z[-1] - base_top) / 2)
    m.cylinder("lidar", x0, 0, top - lidar_h / 2, 0.25 * min(length, width), lidar_h / 2, "z")
    for side in (1, -1):
        m.cylinder("wheels", 0, side * track / 2, radius, radius, wheel_width / 2, "y")
    m.sphere("caster", x0 - (length / 2 - ca["radius"]), 0, ca["radius"], ca["radius"])
    m.write(sys.argv[2], ["drawing mesh of %s, written by scripts/robot_mesh.py from %s" % (robot["name"], sys.argv[1]),
                          "frame: x forward, y left, z up, metres, origin on the floor under the axle centre"])


if __name__ == "__main__":
    main()
