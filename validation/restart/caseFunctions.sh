# Cases and steps shared by Alltest and Allrun (bash; source after
# etc/bashrc and bin/caseTools.sh)
#
# The case: the 200 um test granule (bin/caseTools.sh sgGranuleCase: ~300
# particles of 20 um at 30 vol%, 12^3 cells of 33 um) with the tutorial's
# capillary force, Stokes drag, wet/dry cohesion and friction (mu = 2), so
# that within 0.5 ms the packing is full of sliding contacts with
# tangential histories (collision records).

# rsCase CASE MODEL WRITEINTERVAL ENDTIME [WRITECONTROL]: the small granule
# with collisionModel MODEL (pairCollision | granularCollision), written
# every WRITEINTERVAL (time steps with WRITECONTROL timeStep, the default;
# seconds with adjustableRunTime) to 17 digits (ASCII: the records stay
# readable)
# (the steps of the restart suite are counted at the capillary step of
# maxCapillaryCo 1: the tutorial's larger steps would end the run first)
rsCase() {
    local c="$1" model="$2" wi="$3" end="$4" wc="${5:-timeStep}"
    sgGranuleCase "$c" \
        -set system/controlDict writeControl "$wc" \
        -set system/controlDict writeInterval "$wi" \
        -set system/controlDict endTime "$end" \
        -set system/controlDict writePrecision 17 \
        -set system/controlDict writeFormat ascii \
        -set system/controlDict maxCapillaryCo 1 \
        -set system/controlDict maxDeltaT 2e-5 \
        -set constant/kinematicCloudProperties subModels.collisionModel "$model"
}

# rsRun CASE NP LOG: the solver, serial (NP 1) or on NP ranks
rsRun() {
    local c="$1" np="$2" log="$3"
    if [ "$np" -gt 1 ]; then
        (cd "$c" && timeout 900 mpirun -np "$np" sprayGranuleFoam -parallel > "$log" 2>&1)
    else
        (cd "$c" && timeout 900 sprayGranuleFoam > "$log" 2>&1)
    fi
}

# rsFork SRC DST TIME: a copy of the case SRC holding only its mesh, 0/ and
# the time TIME (serial and processor folders): the run restarts from TIME.
# The copy gets the old time stamps of a real restart: with runTimeModifiable
# yes, OpenFOAM re-reads a dictionary modified less than fileModificationSkew
# (10 s) before the start while it runs, at a moment that depends on the
# machine's speed, and the stock path's results then vary from run to run in
# the 11th digit (measured: two restarts of the same files 9e-11 d apart)
rsFork() {
    local src="$1" dst="$2" t="$3"
    rm -rf "$dst"; mkdir -p "$dst"
    (cd "$src" && tar cf - --exclude='log.*' --exclude='postProcessing' \
        --exclude='[1-9]*' --exclude='0.[0-9]*' .) | (cd "$dst" && tar xf -)
    local d
    for d in "$src" "$src"/processor*; do
        [ -d "$d/$t" ] || continue
        local rel="${d#$src}"
        mkdir -p "$dst$rel"
        cp -r "$d/$t" "$dst$rel/"
        # processor folders: drop later times that tar copied
        if [ -n "$rel" ]; then
            (cd "$dst$rel" && for x in [0-9]*; do
                [ "$x" = 0 ] || [ "$x" = "$t" ] || rm -rf "$x"; done)
        fi
    done
    find "$dst" -exec touch -h -d '1 hour ago' {} +
}

# rsLatest CASE: the latest time folder of a case (or of its processor0)
rsLatest() {
    local d="$1"
    [ -d "$d/processor0" ] && d="$d/processor0"
    (cd "$d" && ls -d [0-9]* 2>/dev/null | sort -g | tail -1)
}

# rsCompare NAME A B TIME TOLX TOLXI [TOLMISS]: PASS/FAIL lines and rows
# (bin/sgResults.py, to $SG_RESULTS) for the particle positions (max
# |dx|/d), the tangential histories (max |dxi| / max |xi|) and the records
# (every one of A in B and back: fewer than TOLMISS, default 0.5, records or
# particles missing on one side), a row of the contact records compared.
# With RS_INFO set (a reason): INFO lines, the path is reported, not a target
rsCompare() {
    local name="$1" a="$2" b="$3" t="$4" tolX="$5" tolXi="$6" tolMiss="${7:-0.5}" tb="$4"
    local out ok=0
    out=$(python3 compareStates.py "$a" "$b" "$t" --timeB "$tb") \
        || { sgVerdict -runtime "${RS_RUNTIME:-}" "$name" 0 "compareStates.py failed"; return 1; }
    get() { awk -v k="$1" '$1==k {print $2}' <<< "$out"; }
    local dx dxi miss recs n rt="${RS_RUNTIME:-}"
    dx=$(get dx_over_d); dxi=$(get dxi_rel); miss=$(get recordsMissing); recs=$(get recordsA)
    n=$(( $(get nA) - $(get nB) ))
    miss=$(( ${miss:-1} + ${n#-} ))
    local q v tol unit what
    while read -r q v tol unit what; do
        if [ -n "$RS_INFO" ]; then
            sgInfo -unit "$unit" -runtime "$rt" "${name}_$q" "$v" "$v $what (tolerance $tol)" "$RS_INFO"
        else
            sgCheck -target "$tol" -unit "$unit" -runtime "$rt" "${name}_$q" "$v" "<" "$tol" "$what" || ok=1
        fi
    done <<EOF
positions $dx $tolX d max |dx|/d at t = $t
tangentialHistory $dxi $tolXi - max |dxi|/max|xi| over $recs contact records
recordsMissing $miss $tolMiss - records or particles missing on one side (of $recs)
EOF
    sgRow "${name}_contactRecords" "$recs" "" - "$rt"
    return $ok
}

# rsTimeOfStep CASE N: the written time of time step N (uniform/time index)
rsTimeOfStep() {
    local d="$1" t
    [ -d "$d/processor0" ] && d="$d/processor0"
    for t in $(cd "$d" && ls -d [0-9]* | sort -g); do
        if [ -f "$d/$t/uniform/time" ] && \
           [ "$(sed -n 's/^index *\([0-9]*\);/\1/p' "$d/$t/uniform/time")" = "$2" ]; then
            echo "$t"; return 0
        fi
    done
    return 1
}

# rsRecordFields TIMEDIR: how many collisionRecords* fields the cloud has
rsRecordFields() {
    ls "$1/lagrangian/kinematicCloud" | grep -c '^collisionRecords'
}

# rsContinue CASE NP: the restart of a prepared case (old time stamps, see
# rsFork), its wall time in RS_RUNTIME
rsContinue() {
    find "$1" -exec touch -h -d '1 hour ago' {} +
    RS_RUNTIME=0
    rsTimed rsRun "$1" "$2" log.sprayGranuleFoam
}

# rsTimed CMD...: run CMD, add its wall time [s] to RS_RUNTIME
rsTimed() {
    local s=$(date +%s.%N)
    "$@"; local rc=$?
    RS_RUNTIME=$(python3 -c "print(round(${RS_RUNTIME:-0} + $(date +%s.%N) - $s, 1))")
    return $rc
}

# rsAddSince START: add the wall time [s] since START (date +%s.%N) to
# RS_RUNTIME
rsAddSince() {
    RS_RUNTIME=$(python3 -c "print(round(${RS_RUNTIME:-0} + $(date +%s.%N) - $1, 1))")
}

# rsStockInfo [MODEL]: with RS_STOCK_INFO set (Allrun), the reason the stock
# pairCollision path's comparisons are INFO, not targets; nothing otherwise
# or for the engine
rsStockInfo() {
    case "${1:-pairCollision}" in pairCollision) echo "${RS_STOCK_INFO:-}" ;; esac
}

# rsSuite WORK N1 N2 END: every restart path, stopped at step N1 and compared
# at step N2 (END: an endTime between steps N2 and N2 + 1); PASS/FAIL lines.
# Every row's runtime_s: the wall time of the runs it judges (the
# uninterrupted run and its continuation; for a check of a reconstructed,
# decomposed or killed case, the run it comes from and the utility or run
# that made it)
rsSuite() {
    local w="$1" n1="$2" n2="$3" end="$4" st=0 t1 t2 s0
    local -A tU    # each uninterrupted serial run's wall time [s]

    # 1. Serial, both DEM paths: uninterrupted and restarted. The engine
    # runs cohesionArea maximum (each contact's largest
    # overlap rides in its collision record next to the tangential
    # history) with the sub-cycle choice and, as granularCollisionCurrentArea,
    # the tutorial's present area and adaptive sub-steps
    local m
    for m in granularCollision granularCollisionCurrentArea pairCollision; do
        RS_RUNTIME=0
        rsCase "$w/serial_$m" "${m%CurrentArea}" 5 "$end"
        if [ "$m" = granularCollision ]; then
            # with the sub-cycle choice and its memory (not adaptive)
            sgSet "$w/serial_$m" constant/kinematicCloudProperties \
                subModels.granularCollisionCoeffs.cohesionArea maximum
            sgSet "$w/serial_$m" constant/kinematicCloudProperties \
                subModels.granularCollisionCoeffs.adaptiveSubSteps false
        elif [ "$m" = granularCollisionCurrentArea ]; then
            sgSet "$w/serial_$m" constant/kinematicCloudProperties \
                subModels.granularCollisionCoeffs.cohesionArea current
        fi
        rsTimed rsRun "$w/serial_$m" 1 log.sprayGranuleFoam
        tU[$m]=$RS_RUNTIME
        t1=$(rsTimeOfStep "$w/serial_$m" "$n1"); t2=$(rsTimeOfStep "$w/serial_$m" "$n2")
        [ -n "$t1" ] && [ -n "$t2" ] || { sgVerdict -runtime "$RS_RUNTIME" serial_$m 0 "no time directory at steps $n1/$n2"; st=1; continue; }
        rsFork "$w/serial_$m" "$w/serial_${m}_restart" "$t1"
        rsTimed rsRun "$w/serial_${m}_restart" 1 log.sprayGranuleFoam
        # the adaptive sub-steps (the tutorial's) keep no sub-cycle memory
        if [ "$m" != granularCollisionCurrentArea ]; then
            grep -q "restarted the sub-cycle memory" "$w/serial_${m}_restart/log.sprayGranuleFoam"
            sgVerdict -runtime "$RS_RUNTIME" serial_${m}_memory $(( $? == 0 )) "the restart read the sub-cycle memory back" || st=1
        fi
        RS_INFO="$(rsStockInfo $m)" rsCompare "restart_serial_$m" "$w/serial_$m" "$w/serial_${m}_restart" "$t2" 1e-10 1e-8 \
            || st=1
    done
    echo "t1 = $t1 (step $n1), t2 = $t2 (step $n2)"

    # 2. Two ranks (stock path): uninterrupted, restarted on 2 ranks
    local p="$w/parallel"
    RS_RUNTIME=0
    rsCase "$p" pairCollision 5 "$end"
    (cd "$p" && decomposePar > log.decomposePar 2>&1)
    rsTimed rsRun "$p" 2 log.sprayGranuleFoam
    local tPar=$RS_RUNTIME
    rsFork "$p" "$p"_restart "$t1"
    rsTimed rsRun "$p"_restart 2 log.sprayGranuleFoam
    # Same decomposition, but the round-off of the stock path's first
    # restarted step (README) grows faster on 2 ranks: 9.5e-8 in the
    # histories after 25 steps
    RS_INFO="$(rsStockInfo)" rsCompare restart_parallel_pairCollision "$p" "$p"_restart "$t2" 1e-9 1e-6 || st=1

    # Reference for the paths that change the decomposition: how far an
    # uninterrupted serial and an uninterrupted 2-rank run are apart at t2
    # (particles matched by position at step 5: the two runs number them
    # differently). A continuation on another decomposition can not be
    # closer to the other run than that; it must stay within twice of it
    # (positions) and four times (histories).
    local t0 ref refX refXi refMiss refRecs
    t0=$(rsTimeOfStep "$p" 5)
    RS_RUNTIME=$(python3 -c "print(${tU[pairCollision]:-0} + $tPar)"); s0=$(date +%s.%N)
    ref=$(python3 compareStates.py "$w/serial_pairCollision" "$p" "$t2" --match "$t0")
    rsAddSince "$s0"
    refX=$(awk '$1=="dx_over_d"{print $2}' <<< "$ref")
    refXi=$(awk '$1=="dxi_rel"{print $2}' <<< "$ref")
    refMiss=$(awk '$1=="recordsMissing"{print $2}' <<< "$ref")
    refRecs=$(awk '$1=="recordsA"{print $2}' <<< "$ref")
    local why="the reference spread of the paths that change the decomposition"
    sgInfo -unit d -runtime "$RS_RUNTIME" uninterrupted_serialVsParallel_positions "$refX" \
        "$refX max |dx|/d, uninterrupted serial vs 2 ranks at t2" "$why"
    sgInfo -runtime "$RS_RUNTIME" uninterrupted_serialVsParallel_tangentialHistory "$refXi" \
        "$refXi max |dxi|/max|xi|, uninterrupted serial vs 2 ranks at t2" "$why"
    sgInfo -runtime "$RS_RUNTIME" uninterrupted_serialVsParallel_recordsMissing "$refMiss" \
        "$refMiss of $refRecs records on one side only, uninterrupted serial vs 2 ranks at t2" "$why"
    local tolX tolXi tolMiss
    # The histories' maximum is set by a few sliding contacts and jumps
    # between runs: four times the spread for them (measured after 5 steps:
    # 2.4e-2 against a spread of 1.1e-2; zeroed histories: O(1))
    tolX=$(python3 -c "print('%.3g' % (2*$refX))"); tolXi=$(python3 -c "print('%.3g' % (4*$refXi))")
    # Records: contacts that formed or broke in one run only as the
    # trajectories drift apart; twice the reference's count plus 1 %
    tolMiss=$(python3 -c "print('%.3g' % (2*$refMiss + 0.01*$refRecs + 0.5))")

    # 3. reconstructPar: ASCII skips the records unless they are named
    local r="$w/reconstructed"
    rsFork "$p" "$r" "$t1"
    cp -r "$r" "$r"_plain
    RS_RUNTIME=$tPar; s0=$(date +%s.%N)
    (cd "$r"_plain && reconstructPar -time "$t1" > log.reconstructPar 2>&1 && rm -rf processor*)
    rsAddSince "$s0"
    local nDefault
    nDefault=$(rsRecordFields "$r"_plain/"$t1")
    sgInfo -runtime "$RS_RUNTIME" reconstructPar_default_recordFields "$nDefault" \
        "$nDefault of 7 collisionRecords* fields reconstructed by plain reconstructPar" \
        "v1912 skips the ASCII labelFieldField/vectorFieldField ones: bin/sgReconstructPar"
    # ... and the restart from it stops (not silently without histories)
    s0=$(date +%s.%N)
    (cd "$r"_plain && timeout 120 sprayGranuleFoam > log.sprayGranuleFoam 2>&1)
    rsAddSince "$s0"
    SG_RUNTIME=$RS_RUNTIME sgExpectFatal reconstructPar_plain_restartRefused "$r"_plain/log.sprayGranuleFoam \
        "cannot find file" "collisionRecords" || st=1
    RS_RUNTIME=$tPar; s0=$(date +%s.%N)
    (cd "$r" && "$SPRAYGRANULE_DIR"/bin/sgReconstructPar -time "$t1" > log.reconstructPar 2>&1)
    rsAddSince "$s0"
    local nFixed
    nFixed=$(rsRecordFields "$r/$t1")
    sgCheck -target 7 -runtime "$RS_RUNTIME" reconstructPar_sg_recordFields "$nFixed" ">" 6.5 \
        "collisionRecords* fields after bin/sgReconstructPar (of 7)" || st=1
    rsCompare reconstructed_t1 "$p" "$r" "$t1" 1 1e-15 || st=1
    # 2 ranks -> serial, against the uninterrupted 2 ranks
    rm -rf "$r"/processor*
    rsContinue "$r" 1
    RS_INFO="$(rsStockInfo)" rsCompare restart_parallelToSerial "$p" "$r" "$t2" "$tolX" "$tolXi" "$tolMiss" || st=1

    # 4. serial -> decomposePar -> 2 ranks, against the uninterrupted serial
    local s="$w/decomposed"
    rsFork "$w/serial_pairCollision" "$s" "$t1"
    # -copyUniform: by default decomposePar links processor*/<t>/uniform to
    # the serial <t>/uniform (the sub-cycle memory and uniform/time live
    # there), so the processor folders would not stand on their own
    RS_RUNTIME=${tU[pairCollision]:-0}; s0=$(date +%s.%N)
    (cd "$s" && decomposePar -copyUniform -time "$t1" > log.decomposePar 2>&1)
    rsAddSince "$s0"
    sgCheck -target 7 -runtime "$RS_RUNTIME" decomposePar_recordFields "$(rsRecordFields "$s/processor0/$t1")" ">" 6.5 \
        "collisionRecords* fields decomposed (of 7)" || st=1
    rm -rf "$s/$t1"     # the run must read the processor folders only
    rsContinue "$s" 2
    RS_INFO="$(rsStockInfo)" rsCompare restart_serialToParallel "$w/serial_pairCollision" "$s" "$t2" "$tolX" "$tolXi" "$tolMiss" \
        || st=1

    # Sensitivity: the serial engine restarted with every tangential history
    # zeroed must fail the serial check
    local z="$w/zeroedHistories"
    rsFork "$w/serial_granularCollision" "$z" "$t1"
    python3 - "$z/$t1/lagrangian/kinematicCloud/collisionRecordsPairData" <<'PY'
import re, sys
f = sys.argv[1]
s = open(f).read()
i = s.index("}", s.index("FoamFile")) + 1
num = r"[-+0-9.eE]+"
body = re.sub(r"\((%s) (%s) (%s)\)" % (num, num, num), "(0 0 0)", s[i:])
open(f, "w").write(s[:i] + body)
PY
    RS_RUNTIME=${tU[granularCollision]:-0}; s0=$(date +%s.%N)
    rsRun "$z" 1 log.sprayGranuleFoam
    # (its own lines and rows aside: they are the object of this check)
    SG_RESULTS= RS_INFO= rsCompare restart_zeroedHistories "$w/serial_granularCollision" "$z" "$t2" 1e-10 1e-8 \
        > "$w/zeroed.txt"
    local caught=$?
    rsAddSince "$s0"
    sgVerdict -runtime "$RS_RUNTIME" sensitivity_zeroedHistories $(( caught != 0 )) \
        "a restart with the histories zeroed fails the check ($(grep positions "$w/zeroed.txt" | sed 's/.*: //'))" \
        || st=1
    # The figures it missed by (rows without a target)
    local zx zxi
    read -r zx zxi < <(python3 compareStates.py "$w/serial_granularCollision" "$z" "$t2" \
        | awk '$1=="dx_over_d"{x=$2} $1=="dxi_rel"{xi=$2} END{print x, xi}')
    sgRow sensitivity_zeroedHistories_positions "$zx" "" d "$RS_RUNTIME"
    sgRow sensitivity_zeroedHistories_tangentialHistory "$zxi" "" - "$RS_RUNTIME"

    # 5. Killed while writing
    rsKill "$w" "$w/serial_granularCollision" "$t2" "${tU[granularCollision]:-0}" || st=1
    return $st
}

# rsKill WORK REFERENCE T2 [REFTIME]: kill -9 the engine run while it
# writes, then check the previous time, the refusal, the clean-up and the
# restart. Each row's runtime_s: the wall time of the steps up to its check
# (the killed run, the refused start, the clean-up, the restart), the
# restart's comparison also REFTIME (the reference run's wall time)
rsKill() {
    local w="$1" ref="$2" t2="$3" k="$1/killed" st=0 s0
    rsFork "$ref" "$k" 0
    rm -rf "$k"/0.[0-9]* "$k"/[1-9]*
    # every step written: more writes to hit
    sgSet "$k" system/controlDict writeInterval 1
    local out
    RS_RUNTIME=0; s0=$(date +%s.%N)
    out=$(python3 killDuringWrite.py "$k" --min-complete 2 --timeout 600)
    rsAddSince "$s0"
    echo "$out" > "$w/killed.txt"
    get() { awk -v k="$1" '$1==k {print $2}' <<< "$out"; }
    local killedAt prev
    killedAt=$(get killedAt); prev=$(get previous)
    if [ "$killedAt" = none ] || [ -z "$killedAt" ] || [ "$(get killedComplete)" = 1 ]; then
        sgVerdict -runtime "$RS_RUNTIME" killDuringWrite 0 "the solver was not caught while writing ($out)"; return 1
    fi
    sgVerdict -runtime "$RS_RUNTIME" killDuringWrite 1 "killed (SIGKILL) while writing $killedAt: $(get filesInKilled) files there (uniform/time written: $(get hadUniformTime)), previous complete time $prev"
    # The previous directory holds what a complete one holds
    local nRef nPrev
    nRef=$(cd "$ref/$(rsTimeOfStep "$ref" 5)" && find . -type f | wc -l)
    nPrev=$(cd "$k/$prev" && find . -type f | wc -l)
    sgCheck -runtime "$RS_RUNTIME" killDuringWrite_previousIntact "$(( nRef - nPrev ))" "<" 0.5 "files missing in $prev against a complete time directory ($nRef)" || st=1
    # The solver refuses the incomplete directory (startFrom latestTime)
    s0=$(date +%s.%N)
    (cd "$k" && timeout 120 sprayGranuleFoam > log.refused 2>&1)
    rsAddSince "$s0"
    SG_RUNTIME=$RS_RUNTIME sgExpectFatal killDuringWrite_refused "$k/log.refused" "is incomplete" "uniform/writeComplete" "sgCleanIncompleteTimes" || st=1
    # Clean-up, then the restart from the latest complete time
    local clean
    s0=$(date +%s.%N)
    clean=$("$SPRAYGRANULE_DIR"/bin/sgCleanIncompleteTimes "$k" | tail -1)
    rsAddSince "$s0"
    if [ "$clean" = "latest complete: $prev" ]; then
        sgVerdict -runtime "$RS_RUNTIME" killDuringWrite_clean 1 "sgCleanIncompleteTimes moved $killedAt aside, $clean"
    else
        sgVerdict -runtime "$RS_RUNTIME" killDuringWrite_clean 0 "$clean (expected $prev)"; st=1
    fi
    s0=$(date +%s.%N)
    (cd "$k" && timeout 600 sprayGranuleFoam > log.sprayGranuleFoam 2>&1)
    rsAddSince "$s0"
    RS_RUNTIME=$(python3 -c "print(round($RS_RUNTIME + ${4:-0}, 1))")
    rsCompare restart_afterKill "$ref" "$k" "$t2" 1e-10 1e-8 || st=1
    return $st
}
