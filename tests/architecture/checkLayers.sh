#!/bin/bash
# The layer rule of doc/architecture.md: an observer (code that only reads the particle
# state: analysis, function objects, post-processing, structure, Voronoi, statistics, VTK
# output and the post utilities) neither includes nor links a solver kernel (libsrc/interactions,
# libsrc/integration). Observers read the solver's result types (libsrc/particles:
# contactStatistics.H, cohesionField.H, material.H, stateIO.H) instead.
#
#   checkLayers.sh SOURCE_DIR [COMPILE_COMMANDS_JSON]
#
# 1. includes: every #include "X" in an observer's sources is checked against the headers of
#    the solver folders;
# 2. links: every observer translation unit in compile_commands.json is checked for a solver
#    folder on its include path (CMake puts a linked library's include directories there, so
#    a link to packFoamInteractions or packFoamIntegration, direct or through another library,
#    shows up as -I.../libsrc/interactions or -I.../libsrc/integration).
# Exit 0 when the rule holds; 1 with one line per breach (file:line, what, why) otherwise.
set -u
src=${1:?usage: checkLayers.sh SOURCE_DIR [COMPILE_COMMANDS_JSON]}
commands=${2:-}
observers="libsrc/analysis libsrc/functionObjects libsrc/postProcessing libsrc/structure libsrc/voronoi
libsrc/statistics libsrc/io applications/utilities/postRDF applications/utilities/postG6
applications/utilities/postVoronoi applications/utilities/postFit"
solver="libsrc/interactions libsrc/integration"

declare -A solverHeader=()
for d in $solver; do
    [ -d "$src/$d" ] || { echo "checkLayers: $src/$d: no such folder (is $src the source tree?)"; exit 2; }
    while IFS= read -r h; do solverHeader[$(basename "$h")]=${h#"$src"/}; done < <(find "$src/$d" -name '*.H')
done
[ ${#solverHeader[@]} -gt 0 ] || { echo "checkLayers: no solver headers found under $src"; exit 2; }

breaches=0
files=()
for d in $observers; do
    [ -d "$src/$d" ] || continue
    while IFS= read -r f; do files+=("$f"); done < <(find "$src/$d" -name '*.[CH]')
done
checked=${#files[@]}
# One pass over every observer source: file:line:#include "X" -> X a solver header?
while IFS=$'\t' read -r where h; do
    if [ -n "${solverHeader[$h]:-}" ]; then
        echo "${where#"$src"/}: includes the solver's ${solverHeader[$h]}; an observer reads the solver's result types (libsrc/particles) instead"
        breaches=$((breaches + 1))
    fi
done < <([ $checked -gt 0 ] && grep -Hn '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "${files[@]}" |
         sed -n 's/^\([^:]*:[0-9]*\):.*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1\t\2/p' |
         awk -F'\t' '{ n = split($2, p, "/"); print $1 "\t" p[n] }')
[ $checked -gt 0 ] || { echo "checkLayers: no observer sources found under $src"; exit 2; }

if [ -n "$commands" ]; then
    [ -f "$commands" ] || { echo "checkLayers: $commands: no such file (configure with CMAKE_EXPORT_COMPILE_COMMANDS)"; exit 2; }
    # compile_commands.json as CMake writes it: one "command" line, then its "file" line.
    units=0
    while IFS=$'\t' read -r file command; do
        for d in $observers; do
            case "$file" in "$src/$d"/*) ;; *) continue ;; esac
            units=$((units + 1))
            for s in $solver; do
                case "$command" in
                    *"-I$src/$s "*|*"-I$src/$s/"*|*"-isystem $src/$s "*)
                        echo "${file#"$src"/}: compiled with $s on its include path: its target links a solver library (${s##*/}); link packFoamParticles/packFoamNeighbours instead"
                        breaches=$((breaches + 1)) ;;
                esac
            done
        done
    done < <(awk '/"command":/ { c = $0; sub(/^[^:]*: "/, "", c); sub(/",?$/, "", c) }
                  /"file":/ { f = $0; sub(/^[^:]*: "/, "", f); sub(/",?$/, "", f); print f "\t" c " " }' "$commands")
    [ $units -gt 0 ] || { echo "checkLayers: no observer translation unit in $commands"; exit 2; }
fi

if [ $breaches -gt 0 ]; then
    echo "checkLayers: $breaches breach(es) of the observer rule (doc/architecture.md)"
    exit 1
fi
echo "checkLayers: $checked observer sources${commands:+ and their compile commands} hold the rule"
