# What a user loads into other tools: function-object series as CSV for pandas and
# spreadsheets.

# format csv: <name>.csv with one plain header row (the column names, no comment lines) that
# Python's csv module reads as the header, and the same numbers as the .dat of the same
# object; `format` beside the entries is the default of every entry; a bad format is
# refused, naming the file, the line, the keyword and the valid choices, with the case as
# it was.
case_functionObjectCsvFormat()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry functions/phiCsv -add \
        "{ type packingDensity; writeControl runTime; writeInterval 10 [us]; wallOffset 5 [um]; surfaceQuantile 0.95; format csv; }" > /dev/null \
        || fail "packDict -add functions/phiCsv"
    packDict c/system/controlDict -entry functions/contactsCsv -add \
        "{ type contactStatistics; writeControl runTime; writeInterval 10 [us]; format csv; }" > /dev/null \
        || fail "packDict -add functions/contactsCsv"
    cp -r c bad
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    [ -f c/postProcessing/phiCsv/0/phiCsv.csv ] || fail "no postProcessing/phiCsv/0/phiCsv.csv: $(ls -R c/postProcessing)"
    [ ! -e c/postProcessing/phiCsv/0/phiCsv.dat ] || fail "format csv wrote a .dat as well"
    [ -f c/postProcessing/phi/0/phi.dat ] || fail "the default format is no longer .dat"
    expectOk python3 - c/postProcessing/phi/0/phi.dat c/postProcessing/phiCsv/0/phiCsv.csv \
        c/postProcessing/contacts/0/contacts.dat c/postProcessing/contactsCsv/0/contactsCsv.csv <<'PY'
import csv, math, sys
def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b
args = sys.argv[1:]
for dat, csvFile in zip(args[0::2], args[1::2]):
    lines = open(dat).read().splitlines()
    names = lines[2][2:].split("\t")
    rows = [[float(x) for x in l.split("\t")] for l in lines[3:]]
    with open(csvFile, newline="") as f:
        r = list(csv.reader(f))
    if r[0] != names: sys.exit(f"{csvFile}: header {r[0]} is not the .dat's columns {names}")
    if r[0][0] != "Time [s]": sys.exit(f"{csvFile}: first column {r[0][0]}")
    values = [[float(x) for x in row] for row in r[1:]]
    if len(values) != len(rows) or len(rows) < 3: sys.exit(f"{csvFile}: {len(values)} rows, the .dat {len(rows)}")
    for a, b in zip(values, rows):
        if len(a) != len(b) or not all(same(x, y) for x, y in zip(a, b)):
            sys.exit(f"{csvFile}: row {a} differs from the .dat's {b}")
    print(csvFile, len(values), "rows equal")
PY
    # `format csv;` beside the entries: every entry without its own format writes CSV.
    cp -r bad all
    packDict all/system/controlDict -entry functions/format -add csv > /dev/null || fail "packDict -add functions/format"
    (cd all && packFoam > log.packFoam 2>&1) || fail "run with functions/format csv: $(tail -5 all/log.packFoam)"
    for n in phi z energy contacts phiCsv
    do
        [ -f "all/postProcessing/$n/0/$n.csv" ] || fail "functions { format csv; }: no $n.csv: $(ls -R all/postProcessing)"
    done
    # A bad format: refused before anything is written.
    packDict bad/system/controlDict -entry functions/phiCsv/format -set xlsx > /dev/null || fail "packDict -set format"
    refusedUnchanged bad packFoam
    expectMessage "controlDict" "line $(lineOf bad/system/controlDict xlsx)" "format" "xlsx" "dat" "csv"
}

# etc/paraview/packFoamView.py, run by python3 against a stand-in for paraview.simple that
# records what the script asks of ParaView (no ParaView with Python on the build machines):
# the latest time of the .pvd, Point Gaussian splats of the radius array with ParaView's scale
# function off and ScaleFactor (Gaussian Radius) 1, colour by typeId or -color, the walls as
# a wireframe, a side camera with z up, the time annotated, the PNG written where asked; a
# missing array and an unknown option are refused naming the valid ones.
case_paraviewScriptRendersTheLatestState()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    mkdir -p fake/paraview
    : > fake/paraview/__init__.py
    cat > fake/paraview/simple.py <<'PY'
import json, os, re
log = {"shown": []}
class Obj:
    def __init__(self, kind, **kw):
        self.__dict__.update(kw); self.kind = kind
    def __setattr__(self, k, v):
        self.__dict__[k] = v
class Info:
    def __init__(self, b): self.b = b
    def GetBounds(self): return self.b
class Reader(Obj):
    def __init__(self, kind, **kw):
        Obj.__init__(self, kind, **kw)
        f = kw["FileName"]
        if kind == "PVDReader":
            self.TimestepValues = [float(x) for x in re.findall(r'timestep="([^"]+)"', open(f).read())]
        self.PointData = {"radius": 1, "typeId": 1, "coordination": 1, "U": 1}
    def UpdatePipeline(self, t): log["updated"] = t
    def GetDataInformation(self): return Info([0, 4e-5, 0, 4e-5, 0, 6e-5])
class Display(Obj):
    def SetRepresentationType(self, r): self.representation = r
    def RescaleTransferFunctionToDataRange(self, *a): pass
    def SetScalarBarVisibility(self, *a): pass
class Camera:
    def SetFocalPoint(self, *p): log["focal"] = p
    def SetPosition(self, *p): log["position"] = p
    def SetViewUp(self, *p): log["up"] = p
class View(Obj):
    def GetActiveCamera(self): return Camera()
view = View("view")
def PVDReader(**kw): return Reader("PVDReader", **kw)
def XMLPolyDataReader(**kw): return Reader("XMLPolyDataReader", **kw)
def Text(**kw): return Obj("Text", **kw)
def GetActiveViewOrCreate(name): return view
def Show(src, v):
    d = Display("display", source=src); log["shown"].append(d); return d
def ColorBy(d, what): d.colour = what
def ResetCamera(v): pass
def Render(v): pass
def SaveScreenshot(f, v, **kw):
    open(f, "w").write("png")
    out = {"viewTime": v.ViewTime, "file": f, "updated": log["updated"], "focal": log["focal"],
           "position": log["position"], "up": log["up"], "shown": []}
    for d in log["shown"]:
        e = {k: (list(x) if isinstance(x, tuple) else x) for k, x in d.__dict__.items() if k != "source"}
        e["source"] = d.source.kind
        e["text"] = getattr(d.source, "Text", None)
        out["shown"].append(e)
    json.dump(out, open(os.environ["RECORD"], "w"), indent=1)
PY
    export PYTHONPATH=$PWD/fake RECORD=$PWD/record.json
    expectOk python3 "$src/etc/paraview/packFoamView.py" -case c -o pic.png
    [ -f pic.png ] || fail "no pic.png: $out"
    expectOk python3 - record.json c/VTK/particles.pvd <<'PY'
import json, re, sys
r = json.load(open(sys.argv[1]))
times = [float(x) for x in re.findall(r'timestep="([^"]+)"', open(sys.argv[2]).read())]
def check(ok, what):
    if not ok: sys.exit(what + ": " + json.dumps(r, indent=1))
check(r["viewTime"] == max(times) and r["updated"] == max(times), "not the latest time %g" % max(times))
p = [d for d in r["shown"] if d["source"] == "PVDReader"][0]
check(p.get("representation") == "Point Gaussian", "particles not Point Gaussian")
check(p.get("UseScaleFunction") == 0, "Use Scale Function left on")
check(p.get("GaussianRadius") == 1.0 and p.get("ScaleByArray") == 1, "not scaled by the array with factor 1")
check(p.get("SetScaleArray") == ["POINTS", "radius"], "not the radius array")
check(p.get("colour") == ["POINTS", "typeId"], "not coloured by typeId")
w = [d for d in r["shown"] if d["source"] == "XMLPolyDataReader"][0]
check(w.get("representation") == "Wireframe", "walls not a wireframe")
t = [d for d in r["shown"] if d["source"] == "Text"][0]
check(t["text"] == "t = %.4g s" % max(times), "time annotation " + str(t["text"]))
check(r["up"] == [0.0, 0.0, 1.0], "view up not +z")
check(r["position"][2] == r["focal"][2] and r["position"][0] == r["focal"][0] and r["position"][1] < 0, "not a side view")
PY
    expectOk python3 "$src/etc/paraview/packFoamView.py" -case c -color coordination -o pic2.png
    grep -q '"coordination"' record.json || fail "-color coordination not used: $(cat record.json)"
    expectFail python3 "$src/etc/paraview/packFoamView.py" -case c -color phi
    expectMessage "no point array 'phi'" "radius" "typeId"
    expectFail python3 "$src/etc/paraview/packFoamView.py" -case c -colour typeId
    expectMessage "unknown option '-colour'" "-color"
    expectFail python3 "$src/etc/paraview/packFoamView.py" -case nothere
    expectMessage "nothere/VTK/particles.pvd"
}
