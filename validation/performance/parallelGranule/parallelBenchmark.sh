#!/usr/bin/env bash
# parallelBenchmark.sh WORK SIZE ROUNDS [runGranule -set options...]
# The tutorial's granule (runGranule SIZE, omega_o = 150, ratio 0.5, sigma0)
# run serial and on 2 ranks in turn, ROUNDS times each (S P S P ...), on an
# otherwise idle machine: the solver's wall time of each run (the set-up,
# decomposePar and reconstructPar apart), the speed-up as the ratio of the
# fastest serial run to the fastest 2-rank run, and the dry (or last)
# packing density of each path. Rows and lines through the validation kit
# (SG_RESULTS); returns 1 on a missed target (speed-up >= 1.8 only when
# SPEEDUP_TARGET is set: the quick test reports it).
set -u
work="$1"; size="$2"; rounds="$3"; shift 3
. "$SPRAYGRANULE_DIR/bin/caseTools.sh"
rg="$SPRAYGRANULE_DIR/validation/paperStudies/runGranule"
mkdir -p "$work"
status=0

# One set-up (mesh, alpha, packing; runGranule's first serial run is the
# first serial round), copied for every other run
"$rg" "$work" "$size" 150 0.5 1 -variant serial1 "$@" > "$work/log.runGranule_serial1" 2>&1
base="$work/wo150_r0.5_s1_serial1"
[ -f "$base/done" ] && [ "$(cat "$base/done")" = 0 ] \
    || { sgVerdict parallelGranule_setUp 0 "serial run failed (see $base)"; exit 1; }

fresh() {   # fresh NAME: a copy of the set-up case before its run
    local c="$work/$1"
    rm -rf "$c"; cp -r "$base" "$c"
    rm -rf "$c"/0.0* "$c"/[1-9]* "$c"/processor* "$c"/postProcessing "$c"/log.sprayGranuleFoam \
        "$c"/log.granuleAnalysis "$c"/done "$c"/runtime
    echo "$c"
}
walls_s=""; walls_p=""
for k in $(seq 1 "$rounds"); do
    c="$base"
    if [ "$k" -gt 1 ]; then
        c=$(fresh "serial$k"); sgRunSolver "$c" 1; rc=$?
        (cd "$c" && granuleAnalysis -latestTime -noPlot > log.granuleAnalysis 2>&1)
        echo $rc > "$c/done"
    fi
    walls_s="$walls_s $(cat "$c/runtime")"
    c=$(fresh "parallel$k"); sgRunSolver "$c" 2; rc=$?
    (cd "$c" && granuleAnalysis -latestTime -noPlot > log.granuleAnalysis 2>&1)
    echo $rc > "$c/done"
    walls_p="$walls_p $(cat "$c/runtime")"
done

ok=1
for c in "$base" "$work"/serial[0-9]* "$work"/parallel[0-9]*; do
    [ -d "$c" ] || continue
    [ "$(cat "$c/done")" = 0 ] || ok=0
done
# its run time: the solver wall times of all the runs
sgVerdict -runtime "$(python3 -c "print('%.6g' % sum(float(x) for x in '$walls_s $walls_p'.split()))")" \
    parallelGranule_runsEnded $ok "every serial and 2-rank run ended normally ($rounds of each)" || status=1

best_s=$(python3 -c "print(min(float(x) for x in '$walls_s'.split()))")
best_p=$(python3 -c "print(min(float(x) for x in '$walls_p'.split()))")
speedup=$(python3 -c "print($best_s/$best_p)")
sgRow -unit s parallelGranule_serialWall "$best_s" "" s "$best_s"
sgRow -unit s parallelGranule_twoRankWall "$best_p" "" s "$best_p"
what="$(printf %.3g "$speedup"): fastest serial / fastest 2-rank solver wall time ($size granule, runs S P alternating $rounds times: serial$walls_s s, 2 ranks$walls_p s)"
if [ -n "${SPEEDUP_TARGET:-}" ]; then
    sgCheck -runtime "$best_s" parallelGranule_speedup "$speedup" ">=" "$SPEEDUP_TARGET" "${what#*: }" || status=1
else
    sgInfo -runtime "$best_s" parallelGranule_speedup "$speedup" "$what" "a benchmark on the test granule: the target is on the full one (Allrun)"
fi

# the same result on both paths: the engine on 2 ranks follows serial to
# round-off, which the granule's collapse amplifies (validation/granuleCase)
# (its run time: the solver wall times of the two runs compared)
a=$(sgPackingDensity "$base/log.granuleAnalysis")
b=$(sgPackingDensity "$work/parallel1/log.granuleAnalysis")
sgCheck -runtime "$(python3 -c "print('%.6g' % ($(cat "$base/runtime") + $(cat "$work/parallel1/runtime")))")" \
    parallelGranule_packingVsSerial "$(python3 -c "print(abs(${a:-nan} - ${b:-nan}))")" "<=" 0.03 \
    "|packing density at the end, 2 ranks - serial| ($a, $b)" || status=1
exit $status
