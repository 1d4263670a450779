"""The grids of `freeflight grid` at their poses: the O-grid of overset_cylinder_moved.toml centred on
x = 1 (points from -0.5 to 2.5), and the background's holes (iblank 0) under it, at x in (0.5, 1.5).
Usage: check_grid_pose.py RESULTS_FOLDER; exits 1 with a message when either is elsewhere."""

import re
import struct
import sys


def vts_array(path, name, fmt, size):
    s = open(path, "rb").read()
    m = re.search(rb'Name="' + name.encode() + rb'" NumberOfComponents="\d" format="appended" offset="(\d+)"', s)
    if not m:
        sys.exit(f"{path}: no array {name}")
    base = s.find(b"_", s.find(b'<AppendedData encoding="raw">')) + 1
    off = base + int(m.group(1))
    nbytes = struct.unpack("<Q", s[off:off + 8])[0]
    return struct.unpack(f"<{nbytes // size}{fmt}", s[off + 8:off + 8 + nbytes])


def main():
    folder = sys.argv[1]
    pts = vts_array(f"{folder}/assembly/assembly_1.vts", "Points", "d", 8)
    xs = pts[0::3]
    # The cylinder's points: radius 0.5 to 1.5 about x = 1 (cosines at the 48 angles reach +-1 exactly
    # within round-off).
    if abs(min(xs) + 0.5) > 1e-12 or abs(max(xs) - 2.5) > 1e-12:
        sys.exit(f"the O-grid spans x = {min(xs)} .. {max(xs)}, expected -0.5 .. 2.5")
    ib = vts_array(f"{folder}/assembly/assembly_0.vts", "iblank", "i", 4)
    # Background: 32 x 32 cells of 0.25 from -4; cell i has its centre at -4 + 0.25 (i + 0.5).
    holes = [-4 + 0.25 * (c % 32 + 0.5) for c, v in enumerate(ib) if v == 0]
    if not holes or min(holes) < 0.5 or max(holes) > 1.5:
        sys.exit(f"background holes at x = {holes}, expected some, all within 0.5 .. 1.5")


if __name__ == "__main__":
    main()
