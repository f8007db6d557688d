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

# sgTutorialValue FILE ENTRY [TUTORIAL]: an entry of a tutorial's dictionary
# (singleGranule by default), as the cases copied from it start with
sgTutorialValue() {
    foamDictionary -entry "$2" -value "$SPRAYGRANULE_DIR/tutorials/${3:-singleGranule}/$1"
}

# sgRunSolver CASE [NP]: sprayGranuleFoam in CASE, serial (NP = 1, the
# default) or on NP ranks (decomposePar before, sgReconstructPar of the last
# time after, both outside the timing), under a 2 h timeout. Writes
# CASE/runtime (the solver's wall-clock s) and returns the solver's exit
# code, 1 if the decomposition or the reconstruction failed
sgRunSolver() {
    local c="$1" np="${2:-1}" t0 rc
    if [ "$np" -gt 1 ]; then
        sgSet "$c" system/decomposeParDict numberOfSubdomains "$np" \
            && sgSet "$c" system/decomposeParDict coeffs.n "($np 1 1)" \
            && (cd "$c" && decomposePar -force > log.decomposePar 2>&1) \
            || return 1
    fi
    t0=$(date +%s.%N)
    if [ "$np" -gt 1 ]; then
        (cd "$c" && OMPI_MCA_mpi_yield_when_idle=1 timeout 7200 \
            mpirun -np "$np" sprayGranuleFoam -parallel > log.sprayGranuleFoam 2>&1)
    else
        (cd "$c" && timeout 7200 sprayGranuleFoam > log.sprayGranuleFoam 2>&1)
    fi
    rc=$?
    awk "BEGIN{print $(date +%s.%N) - $t0}" > "$c/runtime"
    if [ "$np" -gt 1 ] && [ "$rc" = 0 ]; then
        (cd "$c" && sgReconstructPar -latestTime > log.reconstructPar 2>&1) || rc=1
    fi
    return $rc
}

# sgMeshDrop CASE: mesh, 0/ from 0.orig, drop of alpha.water (setAlphaField)
sgMeshDrop() {
    (cd "$1" && rm -rf 0 && cp -r 0.orig 0 && blockMesh > log.blockMesh 2>&1 \
        && setAlphaField > log.setAlphaField 2>&1)
}

# sgEq11Coupling CASE: the singleGranule tutorial's cloud with the paper's
# two-way coupling instead of the tutorial's drop frame: the reactions
# deposited in the fluid (coupling deposition massWeighted), the particles'
# rigid motion free, the Stokes drag against the fluid (stokesDrag, the
# mixture's viscosity) instead of liquidFrameDrag (validation/momentum)
sgEq11Coupling() {
    local k="$1/constant/kinematicCloudProperties"
    foamDictionary -entry coupling.deposition -set massWeighted "$k" > /dev/null \
    && foamDictionary -entry subModels.granularCollisionCoeffs.rigidMotion -set free "$k" > /dev/null \
    && foamDictionary -entry subModels.particleForces.liquidFrameDrag -remove "$k" > /dev/null \
    && foamDictionary -entry subModels.particleForces.stokesDrag -add "" "$k" > /dev/null
}

# sgGranuleCase CASE [OPTION ...]: the 200 um test granule of the
# validation folders: tutorials/singleGranule shrunk to a drop of radius
# 100 um at the centre of a 0.4 mm box of 12^3 cells (the tutorial's 33 um
# cells), meshed, alpha set (sgMeshDrop) and packed by granulePack (20 um
# particles at 30 vol%, seed 1). Options (edits in the order given, after
# the shrink and before the mesh):
#   -set FILE ENTRY VALUE   a dictionary entry (sgSet)
#   -edit "FUNCTION [ARG ...]"   FUNCTION ARG ... CASE: edits sgSet can not
#                           make (patches, copied dictionaries)
#   -box L N R              box edge [m], cells per direction and the
#                           granule's radius [m] (drop and packing, at the
#                           box's centre; paperStudies' other sizes)
#   -drop R | plane         the liquid only: a drop of radius R [m] (1: the
#                           box full of liquid), or liquid below the box's
#                           mid-plane (flat surfaces); the packing stays
#   -pack "OPTIONS"         granulePack's options other than radius, centre
#                           and seed (default: -diameter 20e-6 -fraction 0.3)
#   -seed S                 granulePack's seed
#   -tutorial NAME          another tutorial, shrunk alike
#   -noPack                 mesh and drop only (evaporatingDrop: no cloud)
# Returns non-zero when the mesh, the drop or the packing fails (their
# logs are in the case).
sgGranuleCase() {
    local c="$1"; shift
    local tut=singleGranule L=0.4e-3 N=12 R=100e-6 centre="(2e-4 2e-4 2e-4)" drop=
    local pack="-diameter 20e-6 -fraction 0.3" seed=1 doPack=1 plane=0
    local edits=() sets=()
    # the options first: the edits apply after the shrink
    while [ $# -gt 0 ]; do
        case "$1" in
            -set) sets+=("$2" "$3" "$4"); edits+=(set); shift 4 ;;
            -edit) sets+=("$2"); edits+=(edit); shift 2 ;;
            -box) L="$2"; N="$3"; R="$4"
                  centre=$(awk "BEGIN{h = $2/2; print \"(\" h \" \" h \" \" h \")\"}")
                  shift 4 ;;
            -drop) if [ "$2" = plane ]; then plane=1; else drop="$2"; fi; shift 2 ;;
            -pack) pack="$2"; shift 2 ;;
            -seed) seed="$2"; shift 2 ;;
            -tutorial) tut="$2"; shift 2 ;;
            -noPack) doPack=0; shift ;;
            *) echo "sgGranuleCase: unknown option $1" >&2; return 1 ;;
        esac
    done
    sgCopyCase "$SPRAYGRANULE_DIR/tutorials/$tut" "$c"
    sed -i "s/^scale .*/scale   $L;/; s/^N .*/N       $N;/" "$c/system/blockMeshDict"
    if [ "$plane" = 1 ]; then
        sgSet "$c" system/setAlphaFieldDict type plane
        sgSet "$c" system/setAlphaFieldDict direction "(0 0 1)"
    else
        sgSet "$c" system/setAlphaFieldDict radius "${drop:-$R}"
    fi
    sgSet "$c" system/setAlphaFieldDict origin "$centre"
    local i=0 k
    for k in "${edits[@]}"; do
        if [ "$k" = set ]; then
            sgSet "$c" "${sets[$i]}" "${sets[$((i + 1))]}" "${sets[$((i + 2))]}"; i=$((i + 3))
        else
            ${sets[$i]} "$c" || return 1; i=$((i + 1))
        fi
    done
    sgMeshDrop "$c" || return 1
    [ "$doPack" = 1 ] || return 0
    (cd "$c" && granulePack -radius "$R" -centre "$centre" -seed "$seed" $pack \
        > log.granulePack 2>&1)
}

# sgPackingDensity [-cluster] [LOG]: the packing density of the last time a
# granuleAnalysis log (or its output on stdin) reports: of the hull of all
# particles, or (-cluster) of the largest cluster of touching particles
sgPackingDensity() {
    local pat='s/.*: N [0-9]*, packing density \([0-9.eE+-]*\).*/\1/p'
    if [ "$1" = -cluster ]; then
        pat='s/.*largest cluster of touching particles.*packing density \([0-9.eE+-]*\).*/\1/p'
        shift
    fi
    sed -n "$pat" "$@" | tail -1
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
