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

# sgCheck NAME VALUE OP LIMIT [UNIT]: prints one PASS/FAIL line; OP is < or >
# Returns 1 on FAIL (a NaN fails).
sgCheck() {
    local ok
    ok=$(python3 -c "
import math,sys
v=float('$2'); l=float('$4')
print(1 if (not math.isnan(v)) and ((v<l) if '$3'=='<' else (v>l)) else 0)" 2>/dev/null)
    if [ "$ok" = 1 ]; then
        echo "PASS $1: $2 $5 ($3 $4)"
    else
        echo "FAIL $1: $2 $5 (required $3 $4)"
        return 1
    fi
}

# sgExpectFatal NAME LOG PATTERN...: the run must end with a FOAM FATAL (IO)
# ERROR whose message contains every PATTERN; never a crash or a hang
sgExpectFatal() {
    local name="$1" log="$2"; shift 2
    if ! grep -q "FOAM FATAL" "$log"; then
        echo "FAIL $name: no FOAM FATAL ERROR (see $log)"; return 1
    fi
    if grep -qE "Segmentation fault|sigSegv::sigHandler|sigFpe::sigHandler|core dumped" "$log"; then
        echo "FAIL $name: crashed (see $log)"; return 1
    fi
    local p
    for p in "$@"; do
        if ! grep -qF -- "$p" "$log"; then
            echo "FAIL $name: the error does not name '$p' (see $log)"; return 1
        fi
    done
    echo "PASS $name: FatalError naming $*"
}
