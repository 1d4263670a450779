#!/usr/bin/env python3
"""Writes rotated_box.fmt for verification/overset/freestream_fixed.toml: the cube [-0.5, 0.5]^3 of
20 x 20 x 20 uniform cells turned by 30 deg about the axis (1, 1, 1) / sqrt(3) through the origin, as a
formatted (ASCII) multi-grid Plot3D file (docs/plot3d.md; 17 significant digits, so the doubles read back
exactly). The turn puts every face of the inner grid oblique to the background's grid lines, so every
receiver's donor stencil has eight distinct trilinear weights. Run: python3 make_rotated_box.py"""
import math

N = 20  # cells per direction
HALF = 0.5
ANGLE = math.radians(30.0)
AXIS = (1.0 / math.sqrt(3.0),) * 3


def rotate(p):
    # Rodrigues: p cos a + (k x p) sin a + k (k . p)(1 - cos a)
    k = AXIS
    c, s = math.cos(ANGLE), math.sin(ANGLE)
    kxp = (k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0])
    kp = sum(k[d] * p[d] for d in range(3))
    return tuple(p[d] * c + kxp[d] * s + k[d] * kp * (1.0 - c) for d in range(3))


def main():
    pts = []
    for kk in range(N + 1):
        for j in range(N + 1):
            for i in range(N + 1):
                p = tuple(-HALF + 2.0 * HALF * n / N for n in (i, j, kk))
                pts.append(rotate(p))
    with open("rotated_box.fmt", "w") as f:
        f.write("1\n{0} {0} {0}\n".format(N + 1))
        for d in range(3):
            for n in range(0, len(pts), 4):
                f.write(" ".join("{:.17g}".format(p[d]) for p in pts[n:n + 4]) + "\n")


if __name__ == "__main__":
    main()
