"""Reads freeflight's VTK XML field snapshots without the VTK Python module, and cuts them with a plane.

A snapshot is <stem>_<step>.vtm, a vtkMultiBlockDataSet listing one StructuredGrid .vts per block
(src/io/vtk_writer.cpp, docs/output-files.md): the XML header, then an appended section encoded "raw",
each array a UInt64 byte count followed by its values in the file's byte order. Points are the block's
vertices, i fastest; cell data (the flow fields and the Int32 iblank) are per cell, i fastest.

cut_block() intersects every cell of a block with the plane z = z0 and returns the cut polygons (in x, y)
with their cells' values: a picture of the field on the plane, cell by cell, as the solver holds it (no
interpolation that would smooth a shock or fill a hole). cut_surface() cuts the wall surface written with
the snapshot (<stem>_surface_<step>.vtp, PolyData quads) into the outlines of the bodies on the plane.

Used by scripts/freeflight_plot.py (the Mach cut pictures of a free flight).
"""

import os
import re
from collections import deque

import numpy as np

NUMPY_TYPES = {"Float64": "f8", "Float32": "f4", "Int32": "i4", "Int64": "i8", "UInt8": "u1",
               "UInt32": "u4", "UInt64": "u8"}
SNAPSHOT_NAME = re.compile(r"^(.+)_(\d{6})\.vtm$")


class Block:
    """One block of a snapshot: name, points (nk+1, nj+1, ni+1, 3), cell fields {name: (nk, nj, ni[, c])}
    and the snapshot's TimeValue (non-dimensional time, or None)."""

    def __init__(self, name, points, fields, time):
        self.name = name
        self.points = points
        self.fields = fields
        self.time = time

    @property
    def cells(self):
        return tuple(n - 1 for n in self.points.shape[2::-1])  # (ni, nj, nk)


def _attributes(text):
    return dict(re.findall(r'(\w+)="([^"]*)"', text))


class _VtkXml:
    """A VTK XML file of freeflight's writer: its header text and its appended raw arrays."""

    def __init__(self, path):
        self.path = path
        with open(path, "rb") as f:
            self.data = f.read()
        marker = b'<AppendedData encoding="raw">'
        at = self.data.find(marker)
        if at < 0:
            raise ValueError(f"{path}: no raw appended data section (not written by freeflight)")
        underscore = self.data.find(b"_", at + len(marker))
        if underscore < 0:
            raise ValueError(f"{path}: the appended data section has no '_' start mark")
        self.base = underscore + 1
        self.head = self.data[:at].decode("utf-8", errors="replace")
        top = _attributes(re.search(r"<VTKFile([^>]*)>", self.head).group(1))
        self.order = "<" if top.get("byte_order", "LittleEndian") == "LittleEndian" else ">"
        self.size_type = np.dtype(self.order + NUMPY_TYPES[top.get("header_type", "UInt32")])
        m = re.search(r'<DataArray[^>]*Name="TimeValue"[^>]*>([^<]*)</DataArray>', self.head)
        self.time = float(m.group(1)) if m else None

    def arrays(self, section):
        """{name: values} of the appended arrays in <section>...</section> of the header."""
        part = re.search(rf"<{section}>(.*?)</{section}>", self.head, re.S)
        out = {}
        for tag in re.findall(r"<DataArray([^>]*)/>", part.group(1) if part else ""):
            attrs = _attributes(tag)
            out[attrs["Name"]] = (self.appended(attrs), int(attrs.get("NumberOfComponents", "1")))
        return out

    def appended(self, attrs):
        offset = self.base + int(attrs["offset"])
        if offset + self.size_type.itemsize > len(self.data):
            raise ValueError(f"{self.path}: array {attrs.get('Name')} starts past the end of the file")
        nbytes = int(np.frombuffer(self.data, self.size_type, 1, offset)[0])
        value_type = np.dtype(self.order + NUMPY_TYPES[attrs["type"]])
        if offset + self.size_type.itemsize + nbytes > len(self.data):
            raise ValueError(f"{self.path}: array {attrs.get('Name')} runs past the end of the file")
        return np.frombuffer(self.data, value_type, nbytes // value_type.itemsize, offset + self.size_type.itemsize)


def read_vts(path, name=None):
    """The block in `path`. Raises ValueError for a file that is not one freeflight's writer made (no raw
    appended section, an array running past the end of the file, a size that does not fit the extent)."""
    f = _VtkXml(path)
    extent = [int(v) for v in re.search(r'WholeExtent="([^"]*)"', f.head).group(1).split()]
    ni, nj, nk = extent[1] - extent[0], extent[3] - extent[2], extent[5] - extent[4]
    fields = {}
    for field, (values, comps) in f.arrays("CellData").items():
        if values.size != ni * nj * nk * comps:
            raise ValueError(f"{path}: field {field} has {values.size} values for {ni} x {nj} x {nk} cells of "
                             f"{comps} components")
        fields[field] = values.reshape((nk, nj, ni) if comps == 1 else (nk, nj, ni, comps))
    points = f.arrays("Points").get("Points")
    if points is None:
        raise ValueError(f"{path}: no points")
    if points[0].size != (ni + 1) * (nj + 1) * (nk + 1) * 3:
        raise ValueError(f"{path}: {points[0].size} point coordinates for {ni + 1} x {nj + 1} x {nk + 1} vertices")
    return Block(name or os.path.splitext(os.path.basename(path))[0], points[0].reshape(nk + 1, nj + 1, ni + 1, 3),
                 fields, f.time)


def read_vtp(path):
    """The quads of a wall surface <stem>_surface_<step>.vtp (coupling/flow_surface_output.hpp): (points
    (n, 3), quads (m, 4) of point indices). Raises ValueError for polygons that are not quads."""
    f = _VtkXml(path)
    points = f.arrays("Points")["Points"][0].reshape(-1, 3)
    polys = f.arrays("Polys")
    connectivity, offsets = polys["connectivity"][0], polys["offsets"][0]
    if connectivity.size != 4 * offsets.size or np.any(offsets != 4 * np.arange(1, offsets.size + 1)):
        raise ValueError(f"{path}: polygons other than quads")
    quads = connectivity.reshape(-1, 4)
    if quads.size and (quads.min() < 0 or quads.max() >= len(points)):
        raise ValueError(f"{path}: a quad refers to a point that is not there")
    return points, quads


def read_vtm(path):
    """The blocks of the multiblock snapshot `path`, in its order."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    blocks = []
    for tag in re.findall(r"<DataSet([^>]*)/>", text):
        attrs = _attributes(tag)
        blocks.append(read_vts(os.path.join(os.path.dirname(path), attrs["file"]), attrs.get("name")))
    return blocks


def snapshots(run_dir):
    """{step: path} of the run's field snapshots (<stem>_<step>.vtm), of its flow stem (`flow` when there
    are several stems: a grid or assembly output beside the flow's)."""
    by_stem = {}
    for f in os.listdir(run_dir):
        m = SNAPSHOT_NAME.match(f)
        if m:
            by_stem.setdefault(m.group(1), {})[int(m.group(2))] = os.path.join(run_dir, f)
    if not by_stem:
        return {}
    stem = "flow" if "flow" in by_stem else sorted(by_stem)[0]
    return by_stem[stem]


def mach_relative_to(block, velocity):
    """|V - velocity| / a per cell, `velocity` in the snapshot's units (a_inf): the Mach number relative to
    a moving body (the store's CG), the same picture in the translating and the pinned mode. The local
    speed of sound from the snapshot's own Mach fields, a = |V| / mach, or |V - V_C| / mach_relative where
    that speed is the larger (no gas constant needed); NaN where both speeds are 0."""
    v = np.asarray(block.fields["velocity"])
    speed = np.linalg.norm(v, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        a = speed / np.asarray(block.fields["mach"])
        if "velocity_relative" in block.fields and "mach_relative" in block.fields:
            speed_c = np.linalg.norm(np.asarray(block.fields["velocity_relative"]), axis=-1)
            a = np.where(speed_c > speed, speed_c / np.asarray(block.fields["mach_relative"]), a)
        return np.linalg.norm(v - np.asarray(velocity, dtype=float), axis=-1) / a


# The 12 edges of a cell as pairs of its 8 corners, a corner numbered di + 2 dj + 4 dk.
CELL_EDGES = [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)]


def cut_block(block, z0, field, skip_blanked=True):
    """The cells of `block` that the plane z = z0 cuts: (polygons (n, 12, 2) in x, y, each padded by
    repeating its last corner; values (n,) of `field`). A cell with iblank 0 (a hole) is left out when
    skip_blanked. The plane is nudged by 1e-7 of the block's z extent off any vertex lying on it, so that a
    plane along grid faces (a symmetry plane) cuts the cells on one side instead of touching both."""
    p = block.points
    z = p[..., 2]
    span = float(z.max() - z.min()) or 1.0
    if np.any(np.abs(z - z0) < 1e-9 * span):
        z0 = z0 + 1e-7 * span
    nk, nj, ni = (n - 1 for n in p.shape[:3])
    offsets = [(dk, dj, di) for dk in (0, 1) for dj in (0, 1) for di in (0, 1)]  # corner 4 dk + 2 dj + di
    # Which cells the plane cuts, from the corners' z alone (views, no copy of the grid's points): only
    # those cells' corners are gathered, a few rows of a large background instead of all of it.
    zc = [z[dk:dk + nk, dj:dj + nj, di:di + ni] for dk, dj, di in offsets]
    cut = (np.minimum.reduce(zc) < z0) & (np.maximum.reduce(zc) > z0)
    if skip_blanked and "iblank" in block.fields:
        cut &= np.asarray(block.fields["iblank"]) != 0
    k, j, i = np.nonzero(cut)  # C order: i fastest, as the cell fields
    values = np.asarray(block.fields[field])[k, j, i]
    if k.size == 0:
        return np.zeros((0, 12, 2)), values
    c = np.stack([p[k + dk, j + dj, i + di] for dk, dj, di in offsets], axis=1)  # (n, 8, 3)
    dz = c[:, :, 2] - z0
    a, b = np.array(CELL_EDGES).T
    za, zb = dz[:, a], dz[:, b]
    crosses = (za < 0.0) != (zb < 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(crosses, za / (za - zb), np.nan)
    pts = c[:, a, :2] + t[..., None] * (c[:, b, :2] - c[:, a, :2])  # (n, 12, 2), NaN where no crossing
    # A plane section of a convex cell is a convex polygon: its corners in the order of their angle about
    # their mean. (The section of a cell twisted out of convexity is drawn as the star this order makes.)
    centre = np.nanmean(pts, axis=1)
    angle = np.arctan2(pts[..., 1] - centre[:, None, 1], pts[..., 0] - centre[:, None, 0])
    angle = np.where(crosses, angle, np.inf)
    order = np.argsort(angle, axis=1)
    pts = np.take_along_axis(pts, order[..., None], axis=1)
    count = crosses.sum(axis=1)
    # Pad with the last real corner: a repeated corner adds nothing to the polygon's area.
    last = np.take_along_axis(pts, (count - 1)[:, None, None].repeat(2, axis=2), axis=1)
    pts = np.where((np.arange(12)[None, :] < count[:, None])[..., None], pts, last)
    return pts, values


def polygon_areas(polygons):
    """The areas of padded polygons (n, m, 2) by the shoelace formula."""
    x, y = polygons[..., 0], polygons[..., 1]
    return 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))


def cut_surface(points, quads, z0):
    """The section of a wall surface (read_vtp) by the plane z = z0: [(closed, xy (k, 2))], its segments
    joined into chains; a closed chain is the outline of a solid's section (a body), an open one where the
    surface is open (a fin's root, which lies inside the body). The plane is nudged off vertices as in
    cut_block."""
    if len(quads) == 0:
        return []
    z = points[:, 2]
    span = float(z.max() - z.min()) or 1.0
    if np.any(np.abs(z - z0) < 1e-9 * span):
        z0 = z0 + 1e-7 * span
    below = z[quads] < z0
    segments = []
    for quad in quads[below.any(axis=1) & ~below.all(axis=1)]:
        pts = []
        for e in range(4):
            a, b = points[quad[e]], points[quad[(e + 1) % 4]]
            if (a[2] < z0) == (b[2] < z0):
                continue
            # An edge two quads share is crossed from its lexicographically smaller end in both, so that
            # both give the same bits and their segments join exactly.
            if tuple(b) < tuple(a):
                a, b = b, a
            t = (z0 - a[2]) / (b[2] - a[2])
            pts.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
        # Two crossings; four at a saddle, where either pairing is a section of the bilinear quad.
        for n in range(0, len(pts) - 1, 2):
            if pts[n] != pts[n + 1]:
                segments.append((pts[n], pts[n + 1]))
    ends = {}
    for n, (p, q) in enumerate(segments):
        ends.setdefault(p, []).append(n)
        ends.setdefault(q, []).append(n)
    used = [False] * len(segments)
    chains = []
    for first in range(len(segments)):
        if used[first]:
            continue
        used[first] = True
        chain = deque(segments[first])
        for forward in (True, False):
            while True:
                tip = chain[-1] if forward else chain[0]
                nxt = next((m for m in ends[tip] if not used[m]), None)
                if nxt is None:
                    break
                used[nxt] = True
                p, q = segments[nxt]
                other = q if p == tip else p
                if forward:
                    chain.append(other)
                else:
                    chain.appendleft(other)
        closed = len(chain) > 3 and chain[0] == chain[-1]
        chains.append((closed, np.array(chain)))
    return chains


def surface_file(vtm):
    """The wall surface written with a snapshot: <stem>_surface_<step>.vtp beside <stem>_<step>.vtm."""
    m = SNAPSHOT_NAME.match(os.path.basename(vtm))
    return os.path.join(os.path.dirname(vtm), f"{m.group(1)}_surface_{m.group(2)}.vtp") if m else None
