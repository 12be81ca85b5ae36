"""openCase.py: a sphWaveFoam case in ParaView, the x-z tank seen face-on.

    pvpython etc/paraview/openCase.py CASE                 an interactive window
    pvbatch  etc/paraview/openCase.py CASE -o view.png     a picture, no window
    SWF_CASE=CASE paraview --script=etc/paraview/openCase.py   the ParaView GUI
    (cd CASE && paraview --script=<repository>/etc/paraview/openCase.py)

Options (after CASE):
    -o FILE         save a picture (PNG) of the view and stop
    -time T         the time to show [s] (default: the last written time)
    -size W H       picture size in pixels (default 1600 x 600)
    -field NAME     colour by this point array (default velocity, by its magnitude)
    -range LO HI    the colour range (default 0 to the largest value at 12 written times
                    spread over the run)
    -state FILE     also save a ParaView state (.pvsm) whose data path is relative to
                    the state file's folder (see tutorials/*/<name>.pvsm)

The tank lies in the x-z plane (points (x, 0, z)); ParaView's default camera looks along
-z, so it would show the tank edge-on. This view looks along +y with z up and x to the
right, in parallel projection: fluid particles as spheres of diameter dx coloured by the
speed |u|, wall and flap particles grey. dx comes from the field data of the files.
On Debian, run it through etc/paraview/pvrun (python3-paraview cannot be installed beside
python3-vtk9, which the build needs).
"""

import glob
import math
import os
import sys

from paraview import simple as pv


def usage(message=None):
    if message:
        sys.stderr.write("openCase.py: " + message + "\n")
    sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
    sys.exit(1 if message else 0)


def parseArguments(argv):
    """(case, options) from the command line; CASE from $SWF_CASE or '.' when absent."""
    opts = {"o": None, "time": None, "size": (1600, 600), "field": "velocity", "range": None, "state": None}
    rest = []
    i = 0
    while i < len(argv):
        a = argv[i].lstrip("-") if argv[i].startswith("-") and len(argv[i]) > 1 else None
        need = {"o": 1, "time": 1, "size": 2, "field": 1, "range": 2, "state": 1}
        if a in ("h", "help"):
            usage()
        if a is None:
            rest.append(argv[i])
            i += 1
            continue
        if a not in need:
            usage("unknown option " + argv[i])
        if i + need[a] >= len(argv):
            usage(argv[i] + " needs " + str(need[a]) + " value(s)")
        vals = argv[i + 1:i + 1 + need[a]]
        try:
            if a in ("size",):
                opts[a] = (int(vals[0]), int(vals[1]))
            elif a in ("range",):
                opts[a] = (float(vals[0]), float(vals[1]))
            elif a == "time":
                opts[a] = float(vals[0])
            else:
                opts[a] = vals[0]
        except ValueError:
            usage(argv[i] + ": not a number: " + " ".join(vals))
        i += 1 + need[a]
    if len(rest) > 1:
        usage("one case only, got " + " ".join(rest))
    case = rest[0] if rest else os.environ.get("SWF_CASE", ".")
    return os.path.abspath(case), opts


def findPvd(case):
    """<case>/<caseName>.pvd, else the only .pvd of the case."""
    if case.endswith(".pvd") and os.path.isfile(case):
        return case
    named = os.path.join(case, os.path.basename(case) + ".pvd")
    if os.path.isfile(named):
        return named
    found = sorted(glob.glob(os.path.join(case, "*.pvd")))
    if len(found) == 1:
        return found[0]
    if not os.path.isdir(case):
        usage("no such case folder: " + case)
    usage("no .pvd in " + case + (": run blockParticles and sphWaveFoam first" if not found
                                  else ": several (" + ", ".join(os.path.basename(f) for f in found) + ")"))


def fieldValue(source, name, default):
    arr = source.FieldData.GetArray(name)
    return arr.GetRange()[0] if arr is not None else default


def largestOverRun(reader, field, times):
    """The largest |field| over up to 12 written times spread over the run."""
    if not times:
        return reader.PointData[field].GetRange(-1)[1]
    picks = sorted(set(times[int(round(k * (len(times) - 1) / 11.0))] for k in range(12)))
    top = 0.0
    for t in picks:
        reader.UpdatePipeline(t)
        top = max(top, reader.PointData[field].GetRange(-1)[1])
    return top


def setUpView(pvdFile, opts, view=None):
    """Builds the pipeline and the camera; returns (view, reader, times)."""
    reader = pv.PVDReader(registrationName=os.path.basename(pvdFile), FileName=pvdFile)
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    if not isinstance(times, list):
        times = [times]
    reader.UpdatePipeline(times[-1] if times else 0)
    field = opts["field"]
    if reader.PointData.GetArray(field) is None:
        usage("no point array '" + field + "' in " + pvdFile + "; there are: " + ", ".join(reader.PointData.keys()))
    dx = fieldValue(reader, "dx", 0.0)
    bounds = reader.GetDataInformation().GetBounds()
    if dx <= 0:   # files without dx: the spacing of a square lattice filling the box
        n = max(reader.GetDataInformation().GetNumberOfPoints(), 1)
        dx = math.sqrt(max((bounds[1] - bounds[0]) * (bounds[5] - bounds[4]), 1e-12) / n)

    # Fluid (type 0) coloured, boundary particles (walls 1, bodies 2) grey.
    fluid = pv.Threshold(registrationName="fluid", Input=reader)
    fluid.Scalars = ["POINTS", "type"]
    fluid.LowerThreshold, fluid.UpperThreshold = 0, 0
    walls = pv.Threshold(registrationName="walls and bodies", Input=reader)
    walls.Scalars = ["POINTS", "type"]
    walls.LowerThreshold, walls.UpperThreshold = 1, 255

    view = view or pv.GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(opts["size"])
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0

    fd = pv.Show(fluid, view)
    fd.SetRepresentationType("Point Gaussian")
    fd.ShaderPreset = "Sphere"
    fd.GaussianRadius = 0.5 * dx
    pv.ColorBy(fd, ("POINTS", field, "Magnitude") if reader.PointData[field].GetNumberOfComponents() > 1
               else ("POINTS", field))
    lut = pv.GetColorTransferFunction(field)
    lut.ApplyPreset("Turbo" if "Turbo" in pv.GetLookupTableNames() else "Jet", True)
    lo, hi = opts["range"] if opts["range"] else (0.0, largestOverRun(reader, field, times) or 1.0)
    lut.RescaleTransferFunction(lo, hi)
    lut.AutomaticRescaleRangeMode = "Never"
    pv.GetOpacityTransferFunction(field).RescaleTransferFunction(lo, hi)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "velocity magnitude [m/s]" if field == "velocity" else field
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = bar.RangeLabelFormat = "%.3g"
    fd.SetScalarBarVisibility(view, True)

    wd = pv.Show(walls, view)
    wd.SetRepresentationType("Point Gaussian")
    wd.ShaderPreset = "Sphere"
    wd.GaussianRadius = 0.5 * dx
    wd.ColorArrayName = ["POINTS", ""]
    wd.AmbientColor = wd.DiffuseColor = [0.55, 0.55, 0.55]

    clock = pv.AnnotateTimeFilter(registrationName="time", Input=reader)
    clock.Format = "t = {time:.3f} s"
    cd = pv.Show(clock, view)
    cd.WindowLocation = "Upper Left Corner"
    cd.FontSize = 16
    cd.Color = [0.1, 0.1, 0.1]

    # Look along +y, z up, x to the right; parallel projection, the tank filling the view.
    # Rendered once first: ParaView resets the camera at a view's first render.
    pv.Render(view)
    cx, cz = 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[4] + bounds[5])
    width, height = bounds[1] - bounds[0] + 2 * dx, bounds[5] - bounds[4] + 2 * dx
    aspect = float(opts["size"][0]) / opts["size"][1]
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx, 0.0, cz]
    view.CameraPosition = [cx, -10.0 * max(width, height), cz]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelScale = 0.5 * max(height * 1.25, width / aspect * 1.05)
    # The colour bar where the tank leaves room: above a long tank, beside a tall one.
    if width / (2 * view.CameraParallelScale * aspect) > 0.75:
        bar.Orientation, bar.Position, bar.ScalarBarLength = "Horizontal", [0.62, 0.8], 0.33
    else:
        bar.Orientation, bar.Position, bar.ScalarBarLength = "Vertical", [0.9, 0.12], 0.75
    view.CenterOfRotation = [cx, 0.0, cz]

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    show = opts["time"] if opts["time"] is not None else (times[-1] if times else 0.0)
    if times:
        show = min(times, key=lambda t: abs(t - show))
    scene.AnimationTime = show
    view.ViewTime = show
    pv.SetActiveSource(reader)
    return view, reader, times


def saveState(stateFile, pvdFile):
    """The state with the .pvd's path relative to the state file's folder."""
    stateFile = os.path.abspath(stateFile)
    pv.SaveState(stateFile)
    rel = os.path.relpath(pvdFile, os.path.dirname(stateFile))
    with open(stateFile) as f:
        text = f.read()
    text = text.replace('value="' + pvdFile + '"', 'value="' + rel + '"')
    tmp = stateFile + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, stateFile)
    print("openCase.py: state " + stateFile + " (data: " + rel + ", relative to the state's folder)")


def main(argv):
    case, opts = parseArguments(argv)
    pvdFile = findPvd(case)
    view, reader, times = setUpView(pvdFile, opts)
    pv.Render(view)
    print("openCase.py: " + pvdFile + ", " + str(len(times)) + " times, showing t = " + str(view.ViewTime))
    if opts["state"]:
        saveState(opts["state"], pvdFile)
    if opts["o"]:
        pv.SaveScreenshot(opts["o"], view, ImageResolution=list(opts["size"]))
        print("openCase.py: wrote " + os.path.abspath(opts["o"]))
    elif not opts["state"] and not fromGui():
        try:
            pv.Interact(view)        # pvpython: a window until 'q'
        except RuntimeError:         # pvbatch cannot interact
            usage("this ParaView cannot open a window here: give -o FILE.png for a picture")


def fromGui():
    """Run by the ParaView GUI (--script or the Python shell): sys.argv is [''] there."""
    import paraview
    return bool(getattr(paraview, "fromGUI", False)) or not sys.argv or not sys.argv[0]


if __name__ == "__main__":
    # The GUI's --script passes no arguments of its own: the case is $SWF_CASE or '.'.
    main([] if fromGui() else sys.argv[1:])
