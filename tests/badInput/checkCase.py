#!/usr/bin/python3
"""Reads every time folder of a case and its .pvd with VTK's own reader, as ParaView would.

    /usr/bin/python3 checkCase.py <caseDir> [--complete]

Every folder whose name is a number must hold a particles.vtp that vtkXMLPolyDataReader
reads without an error, with as many points as 0/particles.vtp, its field `time` equal to
the folder's uniform/time value (times other than 0); every DataSet of <case>.pvd must
name such a folder. With --complete (after a run that ended normally), the .pvd lists
exactly the time folders and no temporary (*.tmp*, *.old.*) is left. Exits 1 with a
message on the first problem."""

import os
import re
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonCore import vtkObject
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as e:
    sys.exit(f"checkCase.py: cannot import VTK ({e}); run with /usr/bin/python3 and python3-vtk9")


def fail(message):
    sys.exit(f"checkCase.py: {message}")


def is_number(name):
    try:
        float(name)
        return not name.startswith((" ", "+")) and name.strip() == name and "n" not in name.lower()
    except ValueError:
        return False


def read_vtp(path):
    errors = []
    reader = vtkXMLPolyDataReader()
    reader.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
    reader.SetFileName(path)
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        fail(f"{path}: VTK's reader reports an error")
    poly = reader.GetOutput()
    fd = poly.GetFieldData()
    t = fd.GetArray("time")
    if t is None or t.GetNumberOfTuples() != 1:
        fail(f"{path}: no field 'time'")
    return poly.GetNumberOfPoints(), t.GetTuple1(0)


def uniform_time(folder):
    path = os.path.join(folder, "uniform", "time")
    if not os.path.isfile(path):
        fail(f"{path}: missing")
    with open(path) as f:
        m = re.search(r"^\s*value\s+([^;\s]+)\s*;", f.read(), re.M)
    if not m:
        fail(f"{path}: no value")
    return float(m.group(1))


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    complete = "--complete" in sys.argv[1:]
    if len(args) != 1:
        sys.exit(__doc__)
    case = os.path.abspath(args[0])
    vtkObject.GlobalWarningDisplayOff()

    times = sorted((e for e in os.listdir(case) if is_number(e) and os.path.isdir(os.path.join(case, e))),
                   key=float)
    if "0" not in times:
        fail(f"{case}: no time 0")
    n0, _ = read_vtp(os.path.join(case, "0", "particles.vtp"))
    held = []
    for name in times:
        folder = os.path.join(case, name)
        n, t = read_vtp(os.path.join(folder, "particles.vtp"))
        if n != n0:
            fail(f"{folder}/particles.vtp: {n} points, time 0 has {n0}")
        if name != "0":
            u = uniform_time(folder)
            if abs(u - t) > 1e-12 * max(1.0, abs(t)):
                fail(f"{folder}: uniform/time {u} but particles.vtp time {t}")
        held.append(t)
    # Each folder's name stands for its own time: nearer to it than half-way to a neighbour's.
    for i, name in enumerate(times):
        gaps = [abs(held[i] - held[j]) for j in (i - 1, i + 1) if 0 <= j < len(held)]
        if gaps and not abs(float(name) - held[i]) < 0.5 * min(gaps):
            fail(f"{case}/{name}: holds time {held[i]!r}, nearer another folder's time")

    pvd = os.path.join(case, os.path.basename(case) + ".pvd")
    if not os.path.isfile(pvd):
        fail(f"{pvd}: missing")
    root = ET.parse(pvd).getroot()
    listed = [d.get("timestep") for d in root.findall("./Collection/DataSet")]
    for d in root.findall("./Collection/DataSet"):
        if d.get("file") != f"{d.get('timestep')}/particles.vtp" or d.get("timestep") not in times:
            fail(f"{pvd}: DataSet {d.attrib} names no time folder of the case")
    leftovers = sorted(e for e in os.listdir(case) if ".tmp" in e or ".old." in e)
    if complete:
        if listed != times:
            fail(f"{pvd}: lists {listed}, the case has {times}")
        if leftovers:
            fail(f"{case}: temporaries left: {leftovers}")
    print(f"{case}: {len(times)} time folders and {len(listed)} .pvd entries read with VTK"
          + (f"; left by kills, to go at the next write: {leftovers}" if leftovers else ""))


if __name__ == "__main__":
    main()
