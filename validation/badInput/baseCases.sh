# Base cases of the bad-input fuzz (bash; source after etc/bashrc and
# bin/caseTools.sh). sgBadInputBases DIR makes DIR/granule (the 200 um test
# granule, sgGranuleCase: ~300 particles) and DIR/drop (evaporatingDrop in
# the same 0.4 mm box, no cloud). Both stop after two time steps and write
# every step, so that the cloud functions run and a NaN reaches the written
# fields.
sgBadInputBases() {
    local w="$1" c
    mkdir -p "$w"
    for c in granule drop; do
        local drop=""
        [ $c = drop ] && drop="-tutorial evaporatingDrop -noPack"
        sgGranuleCase "$w/$c" $drop \
            -set system/controlDict endTime 2e-6 \
            -set system/controlDict deltaT 1e-6 \
            -set system/controlDict writeControl timeStep \
            -set system/controlDict writeInterval 1 \
            || { echo "FAIL badInput: set-up of $w/$c (see its log.*)"; return 1; }
    done
    # The unchanged bases must run: otherwise every variant is meaningless
    for c in granule drop; do
        (cd "$w/$c" && timeout 300 sprayGranuleFoam > log.sprayGranuleFoam 2>&1 \
            && rm -rf 1e-06 2e-06 [1-9]*e-06 postProcessing) \
            || { echo "FAIL badInput: the unchanged $c case does not run (see $w/$c/log.sprayGranuleFoam)"; return 1; }
    done
}
