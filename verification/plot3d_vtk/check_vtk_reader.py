#!/usr/bin/env python3
"""Runs verification/plot3d_vtk/moving_ramp.toml and opens its Plot3D output with VTK's own
vtkMultiBlockPLOT3DReader (ParaView's Plot3D reader; Debian package python3-vtk9): the header's Mach is
the one relative to the grid (2.0) and the reader's PressureCoefficient behind the ramp shock is the exact
oblique-shock Cp. Usage: check_vtk_reader.py FREEFLIGHT WORK_DIR. Exit 0 pass, 1 fail, 77 skipped (no VTK
in this Python)."""
import glob
import math
import os
import subprocess
import sys

try:
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader
except ImportError:
    print("VTK's Python module is not installed (Debian: python3-vtk9): skipped")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
EXACT_CP = 0.42666  # Mach 2, 15 deg, gamma 1.4: p2/p1 = 2.1947 (tests/coupling/test_flow_output.cpp)
BETA = math.radians(45.34)
THETA = math.radians(15.0)


def main(freeflight, work):
    out = os.path.join(work, "moving_ramp-results")
    subprocess.run([freeflight, "run", os.path.join(HERE, "moving_ramp.toml"), "--output", out, "--force",
                    "--quiet"], check=True)
    q = sorted(glob.glob(os.path.join(out, "flow_*.q")))[-1]
    reader = vtkMultiBlockPLOT3DReader()
    reader.SetXYZFileName(os.path.join(out, "flow_cells.xyz"))
    reader.SetQFileName(q)
    reader.AutoDetectFormatOn()
    reader.AddFunction(111)  # PressureCoefficient
    reader.AddFunction(112)  # MachNumber
    reader.Update()
    block = reader.GetOutput().GetBlock(0)
    fsmach = block.GetFieldData().GetArray("Properties").GetValue(0)
    cp = block.GetPointData().GetArray("PressureCoefficient")
    mach = block.GetPointData().GetArray("MachNumber")
    failures = []
    if abs(fsmach - 2.0) > 1e-12:
        failures.append(f"header Mach {fsmach}, expected 2.0 (relative to the grid)")
    worst, behind, upstream = 0.0, 0, 0
    for n in range(block.GetNumberOfPoints()):
        x, y, _ = block.GetPoint(n)
        if x < -0.1 and y > 0.2:
            upstream += 1
            if abs(mach.GetValue(n) - 2.0) > 1e-5:
                failures.append(f"Mach {mach.GetValue(n)} upstream at ({x:.3f}, {y:.3f})")
        wall, shock = x * math.tan(THETA), x * math.tan(BETA)
        if 0.6 <= x <= 1.2 and y <= wall + 0.5 * (shock - wall):
            behind += 1
            worst = max(worst, abs(cp.GetValue(n) - EXACT_CP))
    print(f"VTK {q}: header Mach {fsmach}; Cp behind the shock within {worst:.2e} of {EXACT_CP} "
          f"({behind} cells); {upstream} upstream cells at Mach 2")
    if behind < 50 or upstream < 20:
        failures.append("too few cells sampled")
    if worst > 0.01 * EXACT_CP:
        failures.append(f"Cp off by {worst} behind the shock")
    for f in failures[:10]:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
