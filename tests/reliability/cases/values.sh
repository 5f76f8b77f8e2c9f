# Values refused when read: the file, the line and the keyword named; nothing written.

# An unknown tangential model: the valid choices listed, the file and line named.
case_unknownTangentialModel()
{
    tinyCaseWithZero c
    sed -i 's/type[ \t]*mindlinDeresiewicz;/type coulombSpring;/' c/constant/interactionProperties
    local line
    line=$(lineOf c/constant/interactionProperties coulombSpring)
    refusedUnchanged c packFoam
    expectMessage "constant/interactionProperties" "line $line" "coulombSpring" "mindlinDeresiewicz" "none"
}

# refusedValue FILE KEYWORD VALUE [PATTERN]: set KEYWORD (the line matching PATTERN, default
# the keyword's first line) to VALUE in FILE of a tiny case with time 0; packFoam refuses it,
# naming the file, the line and the keyword; nothing changes.
refusedValue()
{
    local file=$1 key=$2 value=$3 line
    tinyCaseWithZero c
    line=$(grep -nE "^[[:space:]]*$key[[:space:]]" "c/$file" | head -1 | cut -d: -f1)
    [ -n "$line" ] || fail "no $key in $file"
    sed -i "${line}s|^\([[:space:]]*$key[[:space:]]\+\)[^;]*;|\1$value;|" "c/$file"
    grep -qF -- "$value;" "c/$file" || fail "could not set $key $value"
    refusedUnchanged c packFoam
    expectMessage "$file" "line $line" "$key"
}
case_negativeFrictionIsRefused() { refusedValue constant/interactionProperties mu -0.1; expectMessage ">= 0"; }
case_rollingFrictionAboveOneIsRefused() { refusedValue constant/interactionProperties muR 1.5; expectMessage "\[0, 1\]"; }
case_negativeRollingFrictionIsRefused() { refusedValue constant/interactionProperties muR -0.002; }
case_zeroYoungsModulusIsRefused() { refusedValue constant/particleProperties Y "0 [Pa]"; expectMessage "positive"; }
case_poissonRatioOfOneHalfIsRefused() { refusedValue constant/particleProperties nu 0.5; expectMessage "\(-1, 0.5\)"; }
case_negativeDensityIsRefused() { refusedValue constant/particleProperties rho "-1 [kg/m^3]"; }
case_endTimeBeforeTheStartIsRefused()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    local line
    line=$(grep -n '^endTime' c/system/controlDict | cut -d: -f1)
    packDict c/system/controlDict -entry endTime -set 1e-5 > /dev/null
    refusedUnchanged c packFoam
    expectMessage "system/controlDict" "line $line" "endTime" "before the start time 2e-05"
}
case_endTimeReachedSaysNothingToDo()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    local before
    before=$(snapshot c)
    expectOk bash -c 'cd c && packFoam'
    expectMessage "at endTime already" "nothing to do"
    [ "$before" = "$(snapshot c)" ] || fail "a run with nothing to do changed the case"
}
case_unknownKeywordValueOfDeltaTIsRefused() { refusedValue system/controlDict deltaT "-1e-8"; expectMessage "positive"; }
case_zeroWriteIntervalIsRefused() { refusedValue system/controlDict writeInterval 0; }
case_unknownWriteControlListsTheChoices() { refusedValue system/controlDict writeControl everyStep; expectMessage "adjustableRunTime" "timeStep"; }
case_unknownNormalModelListsTheChoices() { refusedValue constant/interactionProperties type jkr; expectMessage "hertzViscoelastic" "hooke"; }

# Walls' own material: Y <= 0 and nu outside (-1, 0.5) refused where read.
wallMaterial()
{
    tinyCaseWithZero c
    if grep -q "^walls" c/constant/interactionProperties
    then
        fail "the tutorial has a walls entry already: adapt this case"
    fi
    printf '\nwalls\n{\n    Y   %s;\n    nu  %s;\n}\n' "$1" "$2" >> c/constant/interactionProperties
    refusedUnchanged c packFoam
    expectMessage "constant/interactionProperties" "walls"
}
case_wallYoungsModulusZeroIsRefused() { wallMaterial "0 [Pa]" 0.3; expectMessage "keyword Y|Y:|'Y'|Young"; }
case_wallPoissonRatioIsRefused() { wallMaterial "1e6 [Pa]" 0.7; expectMessage "nu" "Poisson"; }

# The initial state: overlaps above the guard's limit, centres outside the box and NaN are
# refused before the first step, naming the time directory's positions and the particles.
case_initialOverlapIsRefused()
{
    tinyCaseWithZero c
    # move particle 1 onto particle 0 (ascii positions: "(x y z)" lines after the count)
    local first
    first=$(grep -m1 '^([^ ]* [^ ]* ' c/0/lagrangian/particles/positions)
    editRow c/0/lagrangian/particles/positions 1 "${first%%)*})"
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/positions" "origId" "overlap"
}

# editRow FILE K EXPR: replace the K-th (0-based) "(x y z)" row of an ascii vector field.
editRow()
{
    # rows are "(x y z)" optionally followed by a cell label, which is kept
    awk -v k="$2" -v row="$3" '/^\([^ ]+ [^ ]+ [^ )]+\)/ { if (n++ == k) { sub(/^\([^)]*\)/, row) } } { print }' "$1" > "$1.edit" \
        && mv "$1.edit" "$1"
}
case_nanPositionIsRefused()
{
    tinyCaseWithZero c
    editRow c/0/lagrangian/particles/positions 3 "(1e-5 nan 2e-5)"
    refusedUnchanged c packFoam
    # ascii: the reader stops at the token (file and line); a binary NaN reaches checkCloud,
    # which names the origId (unit-tested with the post utilities' cloud check)
    expectMessage "0/lagrangian/particles/positions at line [0-9]+" "nan"
}
case_infiniteVelocityIsRefused()
{
    tinyCaseWithZero c
    editRow c/0/lagrangian/particles/U 5 "(0 0 1e999)"
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/U" "origId|1e999|range"
}
case_centreOutsideTheBoxIsRefused()
{
    tinyCaseWithZero c
    editRow c/0/lagrangian/particles/positions 2 "(2e-05 2e-05 1e-03)"
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/positions" "origId" "box|outside"
}
case_negativeDiameterIsRefused()
{
    tinyCaseWithZero c
    awk '/^[0-9.e+-]+$/ { if (n++ == 1) $0 = "-" $0 } { print }' c/0/lagrangian/particles/d > c/d.edit \
        && mv c/d.edit c/0/lagrangian/particles/d
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/d" "origId" "> 0|positive"
}
case_missingCloudPropertiesAtTimeZeroIsRefused()
{
    tinyCaseWithZero c
    rm c/0/uniform/lagrangian/particles/cloudProperties
    refusedUnchanged c packFoam
    expectMessage "cloudProperties" "speciesNames"
}
case_truncatedPositionsIsRefused()
{
    tinyCaseWithZero c
    head -c 1500 c/0/lagrangian/particles/positions > c/p && mv c/p c/0/lagrangian/particles/positions
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/positions"
}
