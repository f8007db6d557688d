# Functions shared by the tests and validation scripts (bash; source it after etc/bashrc)

# sgCopyCase SRC DST: a clean copy of a case (no results, no mesh)
sgCopyCase() {
    rm -rf "$2"; mkdir -p "$2"
    (cd "$1" && tar cf - --exclude='processor*' --exclude='log.*' --exclude='[1-9]*' \
        --exclude='0.[0-9]*' --exclude='postProcessing' --exclude='*.png' --exclude='polyMesh' .) \
        | (cd "$2" && tar xf -)
}

# sgSetCells CASE N: N cells per direction (blockMeshDict's 'N' entry)
sgSetCells() {
    sed -i "s/^N .*/N       $2;/" "$1/system/blockMeshDict"
}

# sgSet CASE FILE ENTRY VALUE: set a dictionary entry (foamDictionary)
sgSet() {
    foamDictionary -entry "$3" -set "$4" "$1/$2" >/dev/null
}

# sgMeshDrop CASE: mesh, 0/ from 0.orig, drop of alpha.water (setAlphaField)
sgMeshDrop() {
    (cd "$1" && rm -rf 0 && cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 \
        && setAlphaField > log.setAlphaField 2>&1)
}

# Verdict lines and result rows: bin/sgResults.py, the same code as the
# Python scripts use. Each prints its line; with SG_RESULTS set (a
# results.csv) it also appends its row (runtime_s: SG_RUNTIME). Options
# come before the arguments.

# sgCheck [-target T] [-unit U] [-runtime R] NAME VALUE OP LIMIT [WHAT]:
# PASS/FAIL line 'NAME: VALUE WHAT (OP LIMIT)'; OP is <, <=, >, >= or ==; a
# NaN fails. Row target: OP LIMIT ('<0.021'). Returns 1 on FAIL.
sgCheck() {
    python3 "$SPRAYGRANULE_DIR/bin/sgResults.py" check "$@"
}

# sgVerdict [-value V] [-target T] [-unit U] [-runtime R] NAME OK TEXT: a
# PASS (OK 1) or FAIL (OK 0) line 'NAME: TEXT' for a check that is not one
# number against a limit; row value 1/0, target >0.5, unit pass unless
# given. Returns 1 on FAIL.
sgVerdict() {
    python3 "$SPRAYGRANULE_DIR/bin/sgResults.py" verdict "$@"
}

# sgInfo [-unit U] [-runtime R] NAME VALUE TEXT [REASON]: an INFO line
# 'NAME: TEXT (REASON)' (a figure without a target: say why) and its row
sgInfo() {
    python3 "$SPRAYGRANULE_DIR/bin/sgResults.py" info "$@"
}

# sgRow [-unit U] NAME VALUE [TARGET [UNIT [RUNTIME]]]: a row without a line
# (a figure reported next to the checks)
sgRow() {
    python3 "$SPRAYGRANULE_DIR/bin/sgResults.py" row "$@"
}

# sgExpectFatal NAME LOG PATTERN...: the run must end with a FOAM FATAL (IO)
# ERROR whose message contains every PATTERN; never a crash or a hang
sgExpectFatal() {
    local name="$1" log="$2"; shift 2
    if ! grep -q "FOAM FATAL" "$log"; then
        sgVerdict "$name" 0 "no FOAM FATAL ERROR (see $log)"; return 1
    fi
    if grep -qE "Segmentation fault|sigSegv::sigHandler|sigFpe::sigHandler|core dumped" "$log"; then
        sgVerdict "$name" 0 "crashed (see $log)"; return 1
    fi
    local p
    for p in "$@"; do
        if ! grep -qF -- "$p" "$log"; then
            sgVerdict "$name" 0 "the error does not name '$p' (see $log)"; return 1
        fi
    done
    sgVerdict "$name" 1 "FatalError naming $*"
}
