# packFoamView.py: a PNG of a packFoam case's latest (or a chosen) state, for pvpython
# (ParaView 5.11; doc/output-formats.md, "A picture without the GUI").
#
#   pvpython $PACKFOAM_PROJECT_DIR/etc/paraview/packFoamView.py [-case DIR] [-time T]
#            [-color ARRAY] [-o FILE.png] [-size W H]
#
# Spheres of VTK/particles.pvd as Point Gaussian splats of their own radius (the `radius`
# array, ScaleFactor 1; ParaView's "Use Scale Function", on by default, would map the radii
# onto splats of 0 to 1 m and is turned off), coloured by typeId (species) or any point
# array (-color coordination, U, d, ...); the box of VTK/walls.vtp as a wireframe; a side
# camera looking horizontally at the box (up against gravity, from constant/g); the time in
# the top left corner. Without a display use `pvpython --force-offscreen-rendering` (or
# `xvfb-run pvpython`). Default output: <case>/packing.png.
import os
import re
import sys


def usage(message=None):
    if message:
        sys.stderr.write("packFoamView.py: " + message + "\n")
    sys.stderr.write("usage: pvpython packFoamView.py [-case DIR] [-time T] [-color ARRAY] [-o FILE.png] [-size W H]\n")
    sys.exit(1 if message else 0)


def parseArgs(argv):
    opts = {"case": ".", "time": None, "color": "typeId", "output": None, "size": (1200, 900)}
    i = 0
    while i < len(argv):
        a = argv[i]
        need = {"-case": 1, "-time": 1, "-color": 1, "-o": 1, "-size": 2}
        if a in ("-help", "--help", "-h"):
            usage()
        if a not in need:
            usage("unknown option '%s' (valid: %s)" % (a, " ".join(sorted(need))))
        if i + need[a] >= len(argv):
            usage("%s needs %d value(s)" % (a, need[a]))
        v = argv[i + 1:i + 1 + need[a]]
        if a == "-case":
            opts["case"] = v[0]
        elif a == "-time":
            try:
                opts["time"] = float(v[0])
            except ValueError:
                usage("-time expects a number, not '%s'" % v[0])
        elif a == "-color":
            opts["color"] = v[0]
        elif a == "-o":
            opts["output"] = v[0]
        else:
            try:
                opts["size"] = (int(v[0]), int(v[1]))
            except ValueError:
                usage("-size expects two whole numbers, not '%s %s'" % (v[0], v[1]))
        i += 1 + need[a]
    return opts


def gravityOf(case):
    """constant/g's value, or (0 0 -9.81) when it cannot be read."""
    try:
        text = open(os.path.join(case, "constant", "g")).read()
        m = re.search(r"\bvalue\s*\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)", text)
        if m:
            g = [float(x) for x in m.groups()]
            if any(g):
                return g
    except (OSError, ValueError):
        pass
    return [0.0, 0.0, -9.81]


def sideCamera(bounds, gravity):
    """Focal point, position and view-up of a horizontal view of the box: up against gravity,
    looking along the horizontal axis the box is thinnest along, from far enough to see it all."""
    lo = [bounds[0], bounds[2], bounds[4]]
    hi = [bounds[1], bounds[3], bounds[5]]
    centre = [0.5 * (a + b) for a, b in zip(lo, hi)]
    span = [b - a for a, b in zip(lo, hi)]
    up = max(range(3), key=lambda k: abs(gravity[k]))
    viewUp = [0.0, 0.0, 0.0]
    viewUp[up] = -1.0 if gravity[up] > 0 else 1.0
    across = [k for k in range(3) if k != up]
    # along the thinner horizontal side (y on a tie: x to the right, as a front view)
    look = min(across, key=lambda k: (span[k], 0 if k == 1 else 1))
    distance = 2.5 * max(span)
    position = list(centre)
    position[look] = lo[look] - distance
    return centre, position, viewUp


def latestTime(times, wanted):
    times = list(times) if isinstance(times, (list, tuple)) else ([times] if times is not None else [])
    if not times:
        return 0.0
    if wanted is None:
        return max(times)
    return min(times, key=lambda t: abs(t - wanted))


def main(argv):
    opts = parseArgs(argv)
    case = opts["case"]
    pvd = os.path.join(case, "VTK", "particles.pvd")
    walls = os.path.join(case, "VTK", "walls.vtp")
    if not os.path.isfile(pvd):
        sys.stderr.write("packFoamView.py: no %s: run initPack / packFoam first (or give -case DIR)\n" % pvd)
        return 1
    output = opts["output"] or os.path.join(case, "packing.png")

    from paraview import simple as pv

    particles = pv.PVDReader(FileName=os.path.abspath(pvd))
    t = latestTime(particles.TimestepValues, opts["time"])
    view = pv.GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(opts["size"])
    view.ViewTime = t
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    particles.UpdatePipeline(t)

    d = pv.Show(particles, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.UseScaleFunction = 0  # on by default: it maps the radii onto 0..1 m splats
    d.GaussianRadius = 1.0  # the mapper's ScaleFactor: splat radius = radius x 1
    names = particles.PointData.keys()
    color = opts["color"]
    if color not in names:
        sys.stderr.write("packFoamView.py: no point array '%s' in %s; arrays: %s\n" % (color, pvd, " ".join(names)))
        return 1
    pv.ColorBy(d, ("POINTS", color))
    d.RescaleTransferFunctionToDataRange(True, False)
    d.SetScalarBarVisibility(view, True)

    if os.path.isfile(walls):
        box = pv.XMLPolyDataReader(FileName=[os.path.abspath(walls)])
        w = pv.Show(box, view)
        w.SetRepresentationType("Wireframe")
        pv.ColorBy(w, None)
        w.AmbientColor = [0.2, 0.2, 0.2]
        w.DiffuseColor = [0.2, 0.2, 0.2]
        bounds = box.GetDataInformation().GetBounds()
    else:
        bounds = particles.GetDataInformation().GetBounds()

    label = pv.Text(Text="t = %.4g s" % t)
    l = pv.Show(label, view)
    l.WindowLocation = "Upper Left Corner"
    l.FontSize = 24
    l.Color = [0.0, 0.0, 0.0]

    focal, position, up = sideCamera(bounds, gravityOf(case))
    camera = view.GetActiveCamera()
    camera.SetFocalPoint(*focal)
    camera.SetPosition(*position)
    camera.SetViewUp(*up)
    view.CameraParallelProjection = 1
    pv.ResetCamera(view)
    pv.Render(view)
    pv.SaveScreenshot(output, view, ImageResolution=list(opts["size"]))
    print("packFoamView.py: %s at t = %.6g s, coloured by %s -> %s" % (pvd, t, color, output))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
