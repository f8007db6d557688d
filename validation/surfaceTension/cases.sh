# Case set-ups of validation/surfaceTension (bash; source after etc/bashrc
# and bin/caseTools.sh)

# stDrop CASE N SIGMA END WRITE: the evaporatingDrop tutorial's 500 um drop
# with no evaporation (a static drop), N cells per mm, largest |U| every
# step (fieldMinMax, postProcessing/Umax)
stDrop() {
    local c="$1"
    sgCopyCase "$SPRAYGRANULE_DIR/tutorials/evaporatingDrop" "$c"; sgSetCells "$c" "$2"
    sgSet "$c" constant/evaporationProperties evaporationModel none
    sgSet "$c" constant/transportProperties sigma "$3"
    sgSet "$c" system/controlDict endTime "$4"
    sgSet "$c" system/controlDict writeInterval "$5"
    cat >> "$c/system/controlDict" <<'FO'
functions
{
    Umax
    {
        type            fieldMinMax;
        libs            ("libfieldFunctionObjects.so");
        fields          (U);
        mode            magnitude;
        writeControl    timeStep;
        writeInterval   1;
        log             false;
    }
}
FO
    sgMeshDrop "$c"
}

# evDrop CASE N END: the evaporatingDrop tutorial as it is, N cells per mm
evDrop() {
    local c="$1"
    sgCopyCase "$SPRAYGRANULE_DIR/tutorials/evaporatingDrop" "$c"; sgSetCells "$c" "$2"
    sgSet "$c" system/controlDict endTime "$3"
    sgMeshDrop "$c"
}

# granule CASE SIGMA: validation/granuleCase's 200 um granule (~300
# particles of the singleGranule tutorial, 0.4 mm box, 12^3 cells, the
# project's DEM engine: validation/stability's base row), the momentum
# report on
. "$SPRAYGRANULE_DIR/validation/stability/stabilityCases.sh"
granule() {
    stabMakeCase base "$1" granularCollision
    sgSet "$1" system/controlDict momentumReport yes
    sgSet "$1" constant/transportProperties sigma "$2"
}

# csf CASE KEY=VALUE...: surface-tension entries of transportProperties
csf() {
    local c="$1"; shift
    local kv
    for kv in "$@"; do
        sgSet "$c" constant/transportProperties "${kv%%=*}" "${kv#*=}"
    done
}

# solve CASE [-parallel]: the solver (nice; 2 ranks with decomposePar),
# wall time in CASE/runtime
solve() {
    local c="$1" t0
    t0=$(date +%s.%N)
    if [ "$2" = "-parallel" ]; then
        (cd "$c" && decomposePar > log.decomposePar 2>&1 \
            && nice -n 5 mpirun -np 2 sprayGranuleFoam -parallel > log.sprayGranuleFoam 2>&1)
    else
        (cd "$c" && nice -n 5 sprayGranuleFoam > log.sprayGranuleFoam 2>&1)
    fi
    python3 -c "print($(date +%s.%N) - $t0)" > "$c/runtime"
}
