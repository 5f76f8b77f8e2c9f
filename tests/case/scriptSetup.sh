# Sourced by the shell tests of tests/case (packSweepTest.sh, paperTutorialsTest.sh):
#   . scriptSetup.sh <name> <project dir> <dir of packFoam> <dir of initPack> <dir of packDict>
# puts the executables (and the packSweep script) first on PATH, sets the packFoam environment,
# makes $work (removed at exit) and defines fail.
set -u
src=$2
export PATH="$src/applications/utilities/packSweep:$3:$4:$5:$PATH"
export PACKFOAM_PROJECT_DIR=$src PACKFOAM_ETC=$src/etc OMP_NUM_THREADS=1
work=$(mktemp -d "/tmp/$1.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
