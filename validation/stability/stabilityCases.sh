# The stability suite's cases (bash; source after etc/bashrc and bin/caseTools.sh).
# Each row is the 200 um test granule (bin/caseTools.sh sgGranuleCase: ~300
# particles of 20 um at 30 vol%, 0.4 mm box, 33 um cells) with one parameter
# changed against the tutorial's base values.
#   stabMakeCase ROW DIR [COLLISION]   build the case of a row
#   stabRows                           every row, in the order of the README
# COLLISION: granularCollision (the fast engine, serial; default) or
# pairCollision (OpenFOAM's stock path, serial or parallel)

stabKcp=constant/kinematicCloudProperties
# The pair law's coefficients live in two dictionaries (engine and stock
# path): every edit goes to both, so a row is the same with either model
stabEngine=subModels.granularCollisionCoeffs
stabStock=subModels.pairCollisionCoeffs.granularContactCoeffs

stabRows() {
    echo base E_x100 E_x0.01 sigma_x10 sigma_x0.1 theta_10 theta_170 \
        omega_0 omega_x10 gamma_0 mu_0 mu_10 evaporation_x100 bimodal_5 dense_60
}

# stabContact CASE KEY VALUE: a contact-law coefficient in both dictionaries
stabContact() {
    sgSet "$1" $stabKcp $stabEngine.$2 "$3"
    sgSet "$1" $stabKcp $stabStock.$2 "$3"
}

# stabRow ROW CASE: the row's change against the base (before the mesh)
stabRow() {
    local row="$1" c="$2"
    case "$row" in
        base) ;;
        E_x100)    stabContact "$c" E 1e9; sgSet "$c" $stabKcp constantProperties.youngsModulus 1e9 ;;
        E_x0.01)   stabContact "$c" E 1e5; sgSet "$c" $stabKcp constantProperties.youngsModulus 1e5 ;;
        sigma_x10)  sgSet "$c" constant/transportProperties sigma 7.07e-2 ;;
        sigma_x0.1) sgSet "$c" constant/transportProperties sigma 7.07e-4 ;;
        theta_10)  sgSet "$c" $stabKcp subModels.particleForces.capillary.theta 10 ;;
        theta_170) sgSet "$c" $stabKcp subModels.particleForces.capillary.theta 170 ;;
        omega_0)   stabContact "$c" omegaWet 0; stabContact "$c" omegaDry 0 ;;
        omega_x10) stabContact "$c" omegaWet 75e4; stabContact "$c" omegaDry 150e4 ;;
        gamma_0)   stabContact "$c" gamma 0 ;;
        mu_0)      stabContact "$c" mu 0 ;;
        mu_10)     stabContact "$c" mu 10 ;;
        evaporation_x100)
            sgSet "$c" constant/evaporationProperties diffusionControlledCoeffs.cSurface 15000 ;;
        bimodal_5)
            # radius ratio 5: 20 um and 4 um, 10 % of the solid volume in the
            # small ones (270 + 3750 particles); one manualInjection per size
            local inj=subModels.injectionModels
            sgSet "$c" $stabKcp $inj.dropSmall \
                "$(foamDictionary -entry $inj.drop -value "$c/$stabKcp")"
            sgSet "$c" $stabKcp $inj.dropSmall.positionsFile '"kinematicCloudPositions2"'
            sgSet "$c" $stabKcp $inj.dropSmall.sizeDistribution.fixedValueDistribution.value 4e-6
            ;;
        dense_60)
            # 20 um particles jam near 0.55 in this drop (R/r = 10, the wall
            # keeps them apart): 13 um ones reach 0.6 (2185 particles)
            sgSet "$c" $stabKcp subModels.injectionModels.drop.sizeDistribution.fixedValueDistribution.value 13e-6 ;;
        *) echo "stabMakeCase: unknown row $row" >&2; return 1 ;;
    esac
}

# stabPackOptions ROW: the row's granulePack options
stabPackOptions() {
    case "$1" in
        bimodal_5) echo "-fraction 0.3 -diameter 20e-6 -diameter2 4e-6 -share2 0.1" ;;
        dense_60)  echo "-fraction 0.6 -diameter 13e-6" ;;
        *)         echo "-fraction 0.3 -diameter 20e-6" ;;
    esac
}

# stabMakeCase ROW DIR [COLLISION]: the 200 um test granule (sgGranuleCase)
# written every 0.5 ms, with the row's change
stabMakeCase() {
    local row="$1" c="$2" coll="${3:-granularCollision}"
    sgGranuleCase "$c" \
        -set system/controlDict writeInterval 0.0005 \
        -set $stabKcp subModels.collisionModel "$coll" \
        -edit "stabRow $row" \
        -pack "$(stabPackOptions "$row")"
}
