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
