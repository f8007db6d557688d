# Base cases of the bad-input fuzz (bash; source after etc/bashrc and
# bin/caseTools.sh). sgBadInputBases DIR makes DIR/granule (singleGranule
# shrunk to the 200 um drop of validation/granuleCase, ~300 particles) and
# DIR/drop (evaporatingDrop, the same 0.4 mm box, no cloud). Both stop after
# two time steps and write every step, so that the cloud functions run and
# a NaN reaches the written fields.
sgBadInputBases() {
    local w="$1" c
    mkdir -p "$w"
    for c in granule drop; do
        local t=singleGranule
        [ $c = drop ] && t=evaporatingDrop
        sgCopyCase "$SPRAYGRANULE_DIR/tutorials/$t" "$w/$c"
        sed -i 's/^scale .*/scale   0.4e-3;/; s/^N .*/N       12;/' "$w/$c/system/blockMeshDict"
        sgSet "$w/$c" system/setAlphaFieldDict radius 100e-6
        sgSet "$w/$c" system/setAlphaFieldDict origin "(2e-4 2e-4 2e-4)"
        sgSet "$w/$c" system/controlDict endTime 2e-6
        sgSet "$w/$c" system/controlDict deltaT 1e-6
        sgSet "$w/$c" system/controlDict writeControl timeStep
        sgSet "$w/$c" system/controlDict writeInterval 1
        sgMeshDrop "$w/$c" || { echo "FAIL badInput: meshing $w/$c"; return 1; }
    done
    (cd "$w/granule" && granulePack -radius 100e-6 -centre '(2e-4 2e-4 2e-4)' \
        -diameter 20e-6 -fraction 0.3 -seed 1 > log.granulePack 2>&1) \
        || { echo "FAIL badInput: granulePack"; return 1; }
    # The unchanged bases must run: otherwise every variant is meaningless
    for c in granule drop; do
        (cd "$w/$c" && timeout 300 sprayGranuleFoam > log.sprayGranuleFoam 2>&1 \
            && rm -rf 1e-06 2e-06 [1-9]*e-06 postProcessing) \
            || { echo "FAIL badInput: the unchanged $c case does not run (see $w/$c/log.sprayGranuleFoam)"; return 1; }
    done
}
