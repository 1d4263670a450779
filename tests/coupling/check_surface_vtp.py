#!/usr/bin/env python3
"""Runs FlowSurfaceOutput.WritesEveryWallFace (tests/coupling/test_flow_surface_output.cpp) and opens the
.vtp it writes with VTK's own XML PolyData reader (ParaView's; Debian package python3-vtk9): 24 quads,
each normal array entry equal to the quad's own normal from its corner order (into the fluid), and the
fields of the test's state: pressure = 0.8 + 0.1 x at the face centre, cp = (p - 1/1.4) / 0.125,
mach_relative = 0.5 / sqrt(1.4 p), body and block as tagged, in_loads 1 on the tagged walls (every cell
solves) and 0 on the untagged one, TimeValue 0.75.
Usage: check_surface_vtp.py TEST_COUPLING WORK_DIR. Exit 0 pass, 1 fail, 77 skipped (no VTK)."""
import math
import os
import subprocess
import sys

try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    print("VTK's Python module is not installed (Debian: python3-vtk9): skipped")
    sys.exit(77)


def main(exe, work):
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ, FF_SURFACE_VTP_DIR=work)
    subprocess.run([exe, "--gtest_filter=FlowSurfaceOutput.WritesEveryWallFace"], check=True, env=env)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(work, "flow_surface_000003.vtp"))
    reader.Update()
    poly = reader.GetOutput()
    failures = []
    if poly.GetNumberOfCells() != 24:
        failures.append(f"{poly.GetNumberOfCells()} cells, expected 24")
    cd = poly.GetCellData()
    arrays = {cd.GetArrayName(a): cd.GetArray(a) for a in range(cd.GetNumberOfArrays())}
    for name in ["pressure", "cp", "mach_relative", "body", "block", "normal", "in_loads"]:
        if name not in arrays:
            failures.append(f"no cell array '{name}'")
    if failures:
        return failures
    time = poly.GetFieldData().GetArray("TimeValue").GetValue(0)
    if time != 0.75:
        failures.append(f"TimeValue {time}")
    counts = {}
    for c in range(poly.GetNumberOfCells()):
        cell = poly.GetCell(c)
        pts = [poly.GetPoint(cell.GetPointId(m)) for m in range(cell.GetNumberOfPoints())]
        if len(pts) != 4:
            failures.append(f"cell {c} has {len(pts)} points")
            continue
        centre = [sum(p[d] for p in pts) / 4 for d in range(3)]
        d1 = [pts[2][d] - pts[0][d] for d in range(3)]
        d2 = [pts[3][d] - pts[1][d] for d in range(3)]
        n = [d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]]
        ln = math.sqrt(sum(v * v for v in n))
        n = [v / ln for v in n]
        given = arrays["normal"].GetTuple3(c)
        if max(abs(n[d] - given[d]) for d in range(3)) > 1e-12:
            failures.append(f"cell {c}: normal {given} but its corners turn about {n}")
        # Into the fluid: the boxes span 0 <= y <= 1, 0 <= z <= 0.5.
        inward = [0.0, 1.0 if centre[1] < 0.5 else -1.0, 0.0] if abs(centre[2]) > 1e-12 else [0.0, 0.0, 1.0]
        if max(abs(given[d] - inward[d]) for d in range(3)) > 1e-12:
            failures.append(f"cell {c} at {centre}: normal {given}, not into the fluid")
        p = arrays["pressure"].GetValue(c)
        if abs(p - (0.8 + 0.1 * centre[0])) > 1e-14:
            failures.append(f"cell {c} at {centre}: pressure {p}")
        cp = arrays["cp"].GetValue(c)
        if abs(cp - (p - 1 / 1.4) / 0.125) > 1e-13:
            failures.append(f"cell {c}: cp {cp}")
        m = arrays["mach_relative"].GetValue(c)
        if abs(m - 0.5 / math.sqrt(1.4 * p)) > 1e-14:
            failures.append(f"cell {c}: mach_relative {m}")
        counted = arrays["in_loads"].GetValue(c)
        if counted != (1.0 if arrays["body"].GetValue(c) >= 0 else 0.0):
            failures.append(f"cell {c}: in_loads {counted} for body {arrays['body'].GetValue(c)}")
        key = (int(arrays["block"].GetValue(c)), int(arrays["body"].GetValue(c)), tuple(inward))
        counts[key] = counts.get(key, 0) + 1
    expected = {(0, 0, (0.0, 1.0, 0.0)): 6, (1, 1, (0.0, 1.0, 0.0)): 6, (1, 0, (0.0, -1.0, 0.0)): 6}
    expected_kmin = {(1, -1, (0.0, 0.0, 1.0)): 6}
    expected.update(expected_kmin)
    if counts != expected:
        failures.append(f"faces by (block, body, normal) {counts}, expected {expected}")
    return failures


if __name__ == "__main__":
    problems = main(sys.argv[1], sys.argv[2])
    for p in problems:
        print("FAIL:", p)
    print("surface .vtp read by VTK:", "failed" if problems else "ok")
    sys.exit(1 if problems else 0)
