# packSweep: sweep dictionaries and values that must be refused (the sweep dictionary, the
# axis and the value or path named; nothing cloned, nothing outside the case touched), values
# that are data and never run, a SLURM script that carries hostile paths intact, and the
# resumption of a case whose initPack was killed.

# sweepTemplate DIR AXES [LINES]: tinyCase DIR with a system/sweepDict whose axes block
# holds AXES, output "../sweep", the commands (true) (no solver: a case is cloned and "run"
# at once) unless LINES (more sweepDict lines, before axes) say otherwise.
sweepTemplate()
{
    local d=$1 axes=$2 lines=${3:-}
    tinyCase "$d"
    {
        echo 'output   "../sweep";'
        printf '%s\n' "$lines"
        case "$lines" in *commands*) ;; *) echo "commands (true);" ;; esac
        echo "axes"
        echo "{"
        printf '    %s\n' "$axes"
        echo "}"
    } > "$d/system/sweepDict"
}

# noPwned: no file named pwned* anywhere below the work directory.
noPwned()
{
    local f
    f=$(find "$work" -name 'pwned*' 2> /dev/null)
    [ -z "$f" ] || fail "a value ran as a command: $f exists
output:
$out"
}

# Values holding $(...), backquotes and ';' inside strings are data: listed by -dry-run,
# cloned into their cases as strings, and never run.
case_valuesAreNotRun()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values ("$(touch pwned1)" "`touch pwned2`" `touch` "a;touch pwned3" "x y"); }'
    expectOk packSweep -case t -dry-run
    expectMessage '5 case\(s\)' 'seed "\$\(touch pwned1\)"' 'seed "`touch pwned2`"' 'seed "a;touch pwned3"'
    noPwned
    [ ! -e sweep ] || fail "-dry-run created the output"
    expectOk packSweep -case t
    noPwned
    local n
    n=$(find sweep -maxdepth 1 -mindepth 1 -type d | wc -l)
    [ "$n" = 5 ] || fail "$n cases, not 5: $(ls sweep)"
    [ "$(packDict "sweep/seed_x_y/system/initPackDict" -entry seed -value)" = "x y" ] \
        || fail "the string \"x y\" did not arrive whole: $(packDict sweep/seed_x_y/system/initPackDict -entry seed)"
    [ "$(packDict "sweep/seed_-(touch_pwned1)/system/initPackDict" -entry seed -value)" = '$(touch pwned1)' ] \
        || fail "the value \$(touch pwned1) did not arrive as a string: $(ls sweep)"
}

# The commands and collect lists are read by packDict too: a "$(...)" in a command is an
# argument, not a command substitution; a collect name that is not a word is refused.
case_commandsAreNotEvaluated()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }' 'commands ("true $(touch pwned1) `touch pwned2`");'
    expectOk packSweep -case t
    noPwned
    [ -f sweep/seed_1/done ] || fail "the case did not finish: $out"
    sweepTemplate u 'seed { file system/initPackDict; entry seed; values (1); }' 'collect ("$(touch pwned3)");'
    expectFail packSweep -case u -dry-run
    expectMessage 'u/system/sweepDict' "collect: '\\\$\(touch pwned3\)' is not a function object name"
    noPwned
}

# A ';' in a value would end the entry and add others (startFrom firstTime after the
# value): packDict -set refuses it, naming the value and saying what a value is.
case_packDictSetInjection()
{
    tinyCase c
    refusedUnchanged c packDict system/controlDict -entry endTime -set '0.01; writeFormat ascii; startFrom firstTime'
    expectMessage "refusing value '0.01; writeFormat ascii; startFrom firstTime'" "'endTime'" "system/controlDict" \
        "more than one value" 'one word, number, "string"'
    refusedUnchanged c packDict system/controlDict -entry endTime -add '3;touch'
    expectMessage "refusing value '3;touch'" "more than one value"
    refusedUnchanged c packDict system/controlDict -entry endTime -set '1 2'
    expectMessage "refusing value '1 2'" "number 2 follows '1'"
    refusedUnchanged c packDict system/controlDict -entry endTime -set '(1 2'
    expectMessage "refusing value '\(1 2'" "'\(' is not closed"
    refusedUnchanged c packDict system/controlDict -entry endTime -set ''
    expectMessage "refusing value ''" "it is empty"
    # one value with units, before or after, one list, one dictionary: accepted
    expectOk packDict c/system/controlDict -entry endTime -set '2e-5 [s]'
    [ "$(packDict c/system/controlDict -entry endTime -value)" = "2e-5 [s]" ] || fail "endTime 2e-5 [s] not set"
    expectOk packDict c/constant/geometry -entry max -set '(40 40 60) [um]'
    expectOk packDict c/system/controlDict -entry solver -set '{ nThreads 1; }'
    [ "$(packDict c/system/controlDict -entry solver/nThreads -value)" = 1 ] || fail "solver { nThreads 1; } not set"
    expectOk packDict c/system/controlDict -entry deltaT -set 'deltaT [0 0 1 0 0 0 0] 1e-9'
    [ "$(packDict c/system/controlDict -entry deltaT -value)" = "deltaT [0 0 1 0 0 0 0] 1e-9" ] || fail "the old form deltaT [..] 1e-9 not set"
}

# The same through a sweep: a value '3;touch' (in sweepDict or with -values) fails the whole
# sweep up front, in -dry-run too, and nothing is cloned.
case_sweepValueInjection()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1 3;touch 2); }'
    refusedUnchanged . packSweep -case t -dry-run
    expectMessage 't/system/sweepDict' "axes/seed/values" "';' inside a \( ... \) list"
    refusedUnchanged . packSweep -case t
    [ ! -e sweep ] || fail "a refused sweep created its output"
    sweepTemplate u 'seed { file system/initPackDict; entry seed; values (1 2); }'
    refusedUnchanged . packSweep -case u -values seed '3;touch' -dry-run
    expectMessage "-values seed: '3;touch' is not a list of values"
    refusedUnchanged . packSweep -case u -values seed '1) ; seed (2' -dry-run
    expectMessage "-values seed: '1\) ; seed \(2' is not a list of values"
    refusedUnchanged . packSweep -case u -values seed '1); #inputMode merge; values (2' -dry-run
    expectMessage "is not a list of values"
}

# -values takes dictionary values: a list with units and a string arrive whole.
case_valuesListsAndUnits()
{
    sweepTemplate t 'max { file constant/geometry; entry max; values ((40 40 60) [um]); }'
    expectOk packSweep -case t -values max '(40 40 60) [um] (40 40 80) [um]' -dry-run
    expectMessage '2 case\(s\)' 'max_\(40_40_60\)_\[um\]' 'constant/geometry: max \(40 40 80\) \[um\]'
}

# An axis file that leaves the case (../..) is refused, naming the sweep dictionary, the
# axis and the path; the file outside is not touched.
case_axisFileOutsideCase()
{
    mkdir -p elsewhere
    printf 'seed 1;\n' > elsewhere/dict
    sweepTemplate t 'seed { file "../elsewhere/dict"; entry seed; values (7); }'
    refusedUnchanged . packSweep -case t
    expectMessage 't/system/sweepDict' "axes/seed/file: '../elsewhere/dict' leads outside the case"
    sweepTemplate u 'seed { file system/../../../../../../../../elsewhere/dict; entry seed; values (7); }'
    refusedUnchanged . packSweep -case u -dry-run
    expectMessage "axes/seed/file: 'system/../../../../../../../../elsewhere/dict' leads outside"
}

# A symlink inside the case that points outside it is refused the same way.
case_axisFileSymlinkOutside()
{
    mkdir -p elsewhere
    printf 'seed 1;\n' > elsewhere/dict
    sweepTemplate t 'seed { file system/shared; entry seed; values (7); }'
    ln -s "$work/elsewhere/dict" t/system/shared
    refusedUnchanged . packSweep -case t
    expectMessage 't/system/sweepDict' "axes/seed/file: 'system/shared' leads outside the case" "elsewhere/dict"
    sweepTemplate u 'seed { file constant/more/initPackDict; entry seed; values (7); }'
    ln -s "$work/t/system" u/constant/more
    refusedUnchanged . packSweep -case u -dry-run
    expectMessage "axes/seed/file: 'constant/more/initPackDict' leads outside the case"
}

# An absolute axis file is refused.
case_axisFileAbsolute()
{
    sweepTemplate t "seed { file $work/t/system/initPackDict; entry seed; values (7); }"
    refusedUnchanged . packSweep -case t -dry-run
    expectMessage 't/system/sweepDict' "axes/seed/file: '$work/t/system/initPackDict' is an absolute path"
}

# A symlink that stays inside the template by an absolute path would lead back to the
# template from the clone: the clone refuses to edit it, and the staged clone is removed.
case_failedCloneRemoved()
{
    sweepTemplate t 'seed { file system/linked; entry seed; values (7); }'
    ln -s "$work/t/system/initPackDict" t/system/linked
    local before
    before=$(snapshot t)
    expectFail packSweep -case t
    expectMessage 'system/linked leads outside the case' 'seed_7: FAILED to clone'
    [ "$(snapshot t)" = "$before" ] || fail "the template changed"
    [ -z "$(find sweep -name '*.tmp*')" ] || fail "a staged clone remains: $(ls -a sweep)"
}

# Clones staged by a packSweep that died (its PID gone) are removed when a sweep starts;
# one of a running process is kept.
case_staleClonesRemoved()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }'
    mkdir -p "sweep/seed_1.tmp99999999.$(uname -n)/system" "sweep/seed_2.tmp99999998/system" "sweep/seed_3.tmp$$.$(uname -n)"
    expectOk packSweep -case t
    expectMessage "removing .*seed_1.tmp99999999" "process 99999999"
    [ ! -e "sweep/seed_1.tmp99999999.$(uname -n)" ] && [ ! -e sweep/seed_2.tmp99999998 ] || fail "stale clones remain: $(ls sweep)"
    [ -d "sweep/seed_3.tmp$$.$(uname -n)" ] || fail "the clone of a running process was removed"
}

# Duplicate values would give the same case twice (and two rows of results.dat): refused,
# naming the axis and the value.
case_duplicateValues()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1 1 2); }'
    refusedUnchanged . packSweep -case t -dry-run
    expectMessage 't/system/sweepDict: axes/seed/values' "value '1' is given more than once"
    refusedUnchanged . packSweep -case t -values seed '3 4 3' -dry-run
    expectMessage "-values seed: value '3' is given more than once"
    # values that differ only in quotes give one case name: refused too
    refusedUnchanged . packSweep -case t -values seed 'ab "ab"' -dry-run
    expectMessage 'two cases get the name seed_ab'
}

# output "..." (a string) names the folder without its quotes.
case_outputQuotedString()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }'
    sed -i "s#^output .*#output \"$work/my out\";#" t/system/sweepDict
    expectOk packSweep -case t -dry-run
    expectMessage "in $work/my out,"
    expectNoMessage '"'
    expectOk packSweep -case t
    [ -f "$work/my out/seed_1/done" ] || fail "no case in '$work/my out': $(ls "$work")"
}

# The SLURM script carries a template and a sweep dictionary with hostile names (spaces,
# $(...), backquotes, quotes) and -values intact: bash -n passes, and its body, run as an
# array task with a packSweep stub, runs no injected command and passes the arguments as
# they are.
case_slurmHostilePaths()
{
    local t="$work/t \$(touch pwned1) \`touch pwned2\` 'q\" x"
    sweepTemplate "$t" 'seed { file system/initPackDict; entry seed; values (1 2 3); }'
    sed -i "s#^output .*#output $work/plain;#" "$t/system/sweepDict"
    cp "$t/system/sweepDict" "$t/system/sweep Dict \$(touch pwned3)"
    expectOk packSweep -case "$t" -dict "$t/system/sweep Dict \$(touch pwned3)" -values seed '1 2' -slurm
    local s=$work/plain/packSweep.slurm
    [ -f "$s" ] || fail "no $s: $out"
    bash -n "$s" || fail "the SLURM script does not parse: $(cat "$s")"
    grep -q '^#SBATCH --array=0-1$' "$s" || fail "array is not 0-1: $(cat "$s")"
    grep -q "^#SBATCH --output=$work/plain/slurm-%A_%a.out$" "$s" || fail "output line: $(cat "$s")"
    mkdir stub
    cat > stub/packSweep << 'STUB'
#!/bin/bash
printf '%s\n' "$@" > "$ARGS_FILE"
STUB
    chmod +x stub/packSweep
    (cd stub && PATH="$work/stub:$PATH" SLURM_ARRAY_TASK_ID=1 ARGS_FILE="$work/args" bash "$s") || fail "the SLURM script failed"
    noPwned
    local expected
    expected=$(printf '%s\n' -case "$t" -dict "$t/system/sweep Dict \$(touch pwned3)" -values seed '1 2' -only 1)
    [ "$(cat args)" = "$expected" ] || fail "the arguments did not arrive intact:
$(cat args)
expected:
$expected"
}

# An output path an #SBATCH line cannot carry (a space) is refused for -slurm, naming it;
# nothing is created.
case_slurmOutputRefused()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }'
    sed -i "s#^output .*#output \"$work/out put\";#" t/system/sweepDict
    refusedUnchanged . packSweep -case t -slurm
    expectMessage "-slurm: the output path '$work/out put'" '#SBATCH' "set 'output' in $work/t/system/sweepDict"
}

# An initPack killed after it wrote time 0 (no End in log.initPack): the resumed sweep
# removes that time 0 and reruns it, instead of failing on "time directory 0 exists".
case_resumeKilledInitPack()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (5); }' 'commands (initPack);'
    expectOk packSweep -case t
    local c=sweep/seed_5
    [ -f $c/done ] && [ -d $c/0 ] || fail "the sweep did not run initPack: $out"
    rm $c/done
    sed -i '/^End/d' $c/log.initPack
    expectOk packSweep -case t
    expectMessage 'seed_5: done'
    [ -f $c/done ] && [ -d $c/0/lagrangian ] || fail "resumed case not finished: $(ls $c)"
    grep -q '^End' $c/log.initPack || fail "initPack was not rerun: $(cat $c/log.initPack)"
    grep -q 'removed    time 0 of an unfinished initPack' $c/provenance || fail "provenance: $(cat $c/provenance)"
}

# -values with an axis the sweep does not have: refused with the list of axes.
case_valuesUnknownAxis()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }'
    refusedUnchanged . packSweep -case t -values sed 1 -dry-run
    expectMessage "-values: no axis 'sed' in $work/t/system/sweepDict \(axes: seed\)"
}

# jobs 0 (sweepDict or -jobs) is refused.
case_jobsZero()
{
    sweepTemplate t 'seed { file system/initPackDict; entry seed; values (1); }' 'jobs 0;'
    refusedUnchanged . packSweep -case t
    expectMessage "jobs must be a positive integer \(got '0'\)"
    sweepTemplate u 'seed { file system/initPackDict; entry seed; values (1); }'
    refusedUnchanged . packSweep -case u -jobs 0
    expectMessage "jobs must be a positive integer \(got '0'\)"
}

# A template without system/sweepDict, and a -dict that does not exist.
case_missingSweepDict()
{
    tinyCase t
    refusedUnchanged . packSweep -case t -dry-run
    expectMessage "no $work/t/system/sweepDict"
    refusedUnchanged . packSweep -case t -dict nowhere/sweepDict -dry-run
    expectMessage "no sweep dictionary 'nowhere/sweepDict'"
}

# An axis entry that is not in its file: refused, naming the file and the entry.
case_axisEntryMissing()
{
    sweepTemplate t 'seed { file system/initPackDict; entry sed; values (1); }'
    refusedUnchanged . packSweep -case t -dry-run
    expectMessage "t/system/sweepDict: axes/seed/entry: 'sed' is not an entry of system/initPackDict"
}

# packDict -items: one item a line as -set takes it back; -items -value and -value print
# a string without its quotes.
case_packDictItems()
{
    printf '%s\n' 'l (1 "a b" (1 2 3) 2e-5 [s] word);' 's "x \"y\" z";' 'n 3;' > d
    expectOk packDict d -entry l -items
    [ "$out" = "$(printf '%s\n' 1 '"a b"' '(1 2 3)' '2e-5 [s]' word)" ] || fail "-items: $out"
    expectOk packDict d -entry l -items -value
    [ "$out" = "$(printf '%s\n' 1 'a b' '(1 2 3)' '2e-5 [s]' word)" ] || fail "-items -value: $out"
    expectOk packDict d -entry s -value
    [ "$out" = 'x "y" z' ] || fail "-value of a string: $out"
    expectFail packDict d -entry n -items
    expectMessage "'n' in d is not a list"
}
