#!/usr/bin/python3
"""Reads a case written by testParticleIO (ParticleIO.writesCaseForVtkReader) with VTK's
own Python reader, as ParaView would: the .pvd collection, then every .vtp it lists.

    /usr/bin/python3 readWithVtk.py <caseDir>

Checks the point count against <caseDir>/expected.txt, the arrays' names, types and
components, one vertex cell per point, and the field data. Exits 1 with a message on
the first problem found."""

import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonCore import vtkObject, VTK_DOUBLE
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as e:  # Debian's python3-vtk9 is importable only from /usr/bin/python3
    sys.exit(f"readWithVtk.py: cannot import VTK ({e}); run with /usr/bin/python3 and python3-vtk9")

# name -> (components, accepted VTK data type names)
POINT_ARRAYS = {
    "velocity": (3, {"double"}),
    "rho": (1, {"double"}),
    "p": (1, {"double"}),
    "mass": (1, {"double"}),
    "x0": (1, {"double"}),
    "z0": (1, {"double"}),
    "id": (1, {"long", "long long", "idtype", "vtkIdType"}),
    "type": (1, {"unsigned char"}),
    "bodyId": (1, {"int"}),
}


def fail(message):
    sys.exit(f"readWithVtk.py: {message}")


def read_expected(case_dir):
    path = os.path.join(case_dir, "expected.txt")
    if not os.path.isfile(path):
        fail(f"cannot find {path}")
    expected = {}
    with open(path) as f:
        for line in f:
            words = line.split()
            if words:
                expected[words[0]] = words[1:]
    try:
        return int(expected["points"][0]), expected["times"]
    except (KeyError, IndexError, ValueError):
        fail(f"{path}: expected 'points N' and 'times T...' lines")


def check_vtp(path, n_points, timestep):
    with open(path, "rb") as f:
        head = f.read(4096)
    for needle in (b'type="PolyData"', b'header_type="UInt64"', b'compressor="vtkZLibDataCompressor"'):
        if needle not in head:
            fail(f"{path}: header lacks {needle.decode()}")

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        fail(f"{path}: VTK reader error code {reader.GetErrorCode()}")
    poly = reader.GetOutput()

    if poly.GetNumberOfPoints() != n_points:
        fail(f"{path}: {poly.GetNumberOfPoints()} points, expected {n_points}")
    if poly.GetPoints().GetDataType() != VTK_DOUBLE:
        fail(f"{path}: points are not Float64")
    if poly.GetNumberOfVerts() != n_points or poly.GetNumberOfCells() != n_points:
        fail(f"{path}: {poly.GetNumberOfVerts()} vertex cells ({poly.GetNumberOfCells()} cells), "
             f"expected one per point ({n_points})")
    verts = poly.GetVerts()
    if verts.GetNumberOfConnectivityIds() != n_points:
        fail(f"{path}: vertex cells do not have one point each")
    for i in range(poly.GetNumberOfPoints()):
        if poly.GetPoint(i)[1] != 0.0:
            fail(f"{path}: point {i} has y = {poly.GetPoint(i)[1]}, expected 0 (x-z plane)")
            break

    pd = poly.GetPointData()
    names = {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
    if names != set(POINT_ARRAYS):
        fail(f"{path}: point arrays {sorted(names)}, expected {sorted(POINT_ARRAYS)}")
    for name, (components, types) in POINT_ARRAYS.items():
        a = pd.GetArray(name)
        if a.GetNumberOfComponents() != components:
            fail(f"{path}: '{name}' has {a.GetNumberOfComponents()} components, expected {components}")
        if a.GetNumberOfTuples() != n_points:
            fail(f"{path}: '{name}' has {a.GetNumberOfTuples()} tuples, expected {n_points}")
        if a.GetDataTypeAsString() not in types:
            fail(f"{path}: '{name}' is {a.GetDataTypeAsString()}, expected one of {sorted(types)}")
        if name == "id" and a.GetDataTypeSize() != 8:
            fail(f"{path}: 'id' is not 64-bit")

    fd = poly.GetFieldData()
    for name in ("time", "dx"):
        a = fd.GetArray(name)
        if a is None or a.GetNumberOfTuples() != 1 or a.GetDataType() != VTK_DOUBLE:
            fail(f"{path}: field data '{name}' missing or not one Float64")
    time = fd.GetArray("time").GetTuple1(0)
    if abs(time - float(timestep)) > 1e-9 * max(1.0, abs(time)):
        fail(f"{path}: field time {time} does not match the .pvd timestep {timestep}")
    bodies = fd.GetAbstractArray("bodyNames")
    if bodies is None or bodies.GetClassName() != "vtkStringArray":
        fail(f"{path}: field data 'bodyNames' missing or not a string array")
    return bodies.GetNumberOfValues()


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: readWithVtk.py <caseDir>")
    case_dir = os.path.abspath(sys.argv[1])
    if not os.path.isdir(case_dir):
        fail(f"cannot open case directory '{case_dir}'")
    vtkObject.GlobalWarningDisplayOff()

    n_points, times = read_expected(case_dir)
    case_name = os.path.basename(case_dir)
    pvd = os.path.join(case_dir, case_name + ".pvd")
    if not os.path.isfile(pvd):
        fail(f"cannot find {pvd}")

    root = ET.parse(pvd).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        fail(f"{pvd}: not a VTKFile of type Collection")
    data_sets = root.findall("./Collection/DataSet")
    steps = [d.get("timestep") for d in data_sets]
    if steps != times:
        fail(f"{pvd}: timesteps {steps}, expected {times}")
    values = [float(s) for s in steps]
    if values != sorted(values):
        fail(f"{pvd}: timesteps not sorted: {steps}")

    for d in data_sets:
        if d.get("part") != "0" or d.get("group") != "":
            fail(f"{pvd}: DataSet {d.attrib} should have group=\"\" part=\"0\"")
        rel = d.get("file")
        if rel != f"{d.get('timestep')}/particles.vtp":
            fail(f"{pvd}: DataSet file '{rel}' is not '<time>/particles.vtp'")
        n_bodies = check_vtp(os.path.join(case_dir, rel), n_points, d.get("timestep"))
        print(f"{rel}: {n_points} points, {len(POINT_ARRAYS)} point arrays, {n_bodies} bodies: OK")

    leftovers = [e for e in os.listdir(case_dir) if ".tmp" in e or ".old" in e]
    if leftovers:
        fail(f"{case_dir}: temporary folders left: {leftovers}")
    print(f"{pvd}: {len(data_sets)} times read with VTK: OK")


if __name__ == "__main__":
    main()
