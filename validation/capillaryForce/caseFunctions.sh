# Functions of the capillary-force validation (bash; source after etc/bashrc).
# One case = a column of cubic cells with a frozen flat liquid surface and one
# particle of radius r = 10 um (Table 1), run by capillaryForceDriver.
# capDrag (environment): the drag force of the cloud, stokesDrag by default.

capDir="${capDir:-$(cd "${BASH_SOURCE[0]%/*}" && pwd)}"
capR=1e-5            # particle radius [m]
capHeight=2e-4       # column height [m]

# capBuildDriver WORKDIR: build the driver (through the project's wmake
# lock) and run it against a snapshot of the library taken under the same
# lock, so that a rebuild in the shared tree cannot change or truncate it
# in the middle of a sweep
capBuildDriver() {
    [ -n "$1" ] && [ -d "$1" ] || { echo "capBuildDriver: give the work folder"; return 1; }
    local lock="$SPRAYGRANULE_DIR/platforms/.wmake.lock" snap="$1/lib"
    (cd "$capDir/capillaryForceDriver" && flock "$lock" wmake) \
        > "$capDir/log.wmake" 2>&1 \
        || { echo "capillaryForce: building the driver failed, see $capDir/log.wmake"; return 1; }
    mkdir -p "$snap"
    flock "$lock" cp "$FOAM_USER_LIBBIN/libsprayGranule.so" "$snap/" || return 1
    export LD_LIBRARY_PATH="$snap:$LD_LIBRARY_PATH"
}

# capCase DIR PROFILE DXOVERR THETA FRAC DEPTHMETHOD ENDTIME DELTAT
#   sets up DIR: mesh of cell size DXOVERR*r, surface at FRAC of the middle
#   cell layer, alpha profile sharp|smooth, contact angle THETA [deg];
#   prints z0
capCase() {
    local d="$1" prof="$2" dxr="$3" th="$4" frac="$5" grad="$6" et="$7" dt="$8"
    local dx nz lxy lz z0 nxy=4
    dx=$(python3 -c "print($dxr*$capR)")
    nz=$(python3 -c "print(max(4, round($capHeight/$dx)))")
    lxy=$(python3 -c "print($nxy*$dx)"); lz=$(python3 -c "print($nz*$dx)")
    z0=$(python3 -c "print(($nz//2 + $frac)*$dx)")
    rm -rf "$d"; cp -r "$capDir/case" "$d"; mkdir -p "$d/0"
    sed -e "s/@DX@/$dx/;s/@NXY@/$nxy/g;s/@NZ@/$nz/g;s/@LXY@/$lxy/g;s/@LZ@/$lz/g" \
        "$d/system/blockMeshDict.template" > "$d/system/blockMeshDict"
    sed -e "s/@ENDTIME@/$et/;s/@DELTAT@/$dt/" \
        "$d/system/controlDict.template" > "$d/system/controlDict"
    sed -e "s/@THETA@/$th/;s/@DEPTH@/$grad/;s/@DRAG@/${capDrag:-stokesDrag}/" \
        "$d/constant/kinematicCloudProperties.template" \
        > "$d/constant/kinematicCloudProperties"
    rm -f "$d"/system/*.template "$d"/constant/*.template
    (cd "$d" && blockMesh > log.blockMesh 2>&1) || return 1
    python3 "$capDir/makeAlpha.py" "$d" $nxy $nz $dx $z0 $prof || return 1
    echo "$z0"
}

# capRun DIR MODE PROFILE DXOVERR THETA FRAC [DEPTHMETHOD ENDTIME DELTAT DEPTH0]
#   sets up and runs one case; the driver writes DIR/out.csv
capRun() {
    local d="$1" mode="$2" prof="$3" dxr="$4" th="$5" frac="$6"
    local grad="${7:-distance}" et="${8:-8.5e-3}" dt="${9:-1e-5}" d0="${10:--0.8}"
    local z0
    z0=$(capCase "$d" "$prof" "$dxr" "$th" "$frac" "$grad" "$et" "$dt") || {
        echo "capillaryForce: case set-up failed in $d"; return 1; }
    local t0 t1 ok=0
    t0=$(date +%s.%N)
    (cd "$d" && capillaryForceDriver -mode "$mode" -z0 "$z0" \
        -diameter "$(python3 -c "print(2*$capR)")" -depth0 "$d0" \
        -output out.csv > log.capillaryForceDriver 2>&1) || ok=1
    t1=$(date +%s.%N)
    # the manifest line capillaryAnalysis.py reads
    # a drag other than the default is part of the method's label
    local label="$grad"
    [ "${capDrag:-stokesDrag}" = stokesDrag ] || label="$grad+$capDrag"
    echo "$mode $d $prof $dxr $th $frac $label $dt $(python3 -c "print(round($t1 - $t0, 3))")" \
        >> "${capManifest:-/dev/null}"
    [ $ok = 0 ] || echo "capillaryForce: driver failed in $d (see log.capillaryForceDriver)"
    return $ok
}

# capSolverRun DIR THETA FRAC ENDTIME [NP]: the settling case run by the project's
# solver sprayGranuleFoam instead of the driver: the interface is evolved by
# MULES (at rest, it stays put), sigma comes from the VoF mixture's
# transportProperties, the particle is injected by manualInjection. The fluid
# set-up is tutorials/evaporatingDrop's with its dictionaries changed here
# (no evaporation, no gravity, Table 1's sigma0). Writes DIR/out.csv as the
# driver's settle mode does (every 105 steps). With NP > 1 it runs on NP
# ranks (decomposePar, simple split in z: the processor boundary at the
# middle of the column, next to the surface).
capSolverRun() {
    local d="$1" th="$2" frac="$3" et="$4" np="${5:-1}" dx z0 tut="$SPRAYGRANULE_DIR/tutorials/evaporatingDrop"
    dx=$(python3 -c "print(1e-3/30)")
    z0=$(capCase "$d" smooth "$(python3 -c "print($dx/$capR)")" "$th" "$frac" distance "$et" 1e-5) \
        || return 1
    cp "$tut"/0.orig/U "$tut"/0.orig/p_rgh "$d/0/"
    cp "$tut"/constant/{g,turbulenceProperties,evaporationProperties,transportProperties} "$d/constant/"
    cp "$tut"/system/{fvSchemes,fvSolution,controlDict} "$d/system/"
    sgSet "$d" constant/evaporationProperties evaporationModel none
    sgSet "$d" constant/transportProperties sigma 7.07e-3
    sgSet "$d" system/fvSolution PIMPLE/pRefPoint "(1e-5 1e-5 1.9e-4)"
    local e
    for e in "application sprayGranuleFoam" "endTime $et" "deltaT 1e-5" \
        "adjustTimeStep no" "writeControl timeStep" "writeInterval 105"; do
        sgSet "$d" system/controlDict ${e% *} "${e#* }"
    done
    python3 - "$d" "$dx" "$z0" "$capR" <<'PY'
import sys
d, dx, z0, r = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
p = d + "/constant/kinematicCloudProperties"
s = open(p).read().replace("    injectionModels {}", """    injectionModels
    {
        release
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       1;
            SOI             0;
            positionsFile   "kinematicCloudPositions";
            U0              (0 0 0);
            sizeDistribution
            {
                type        fixedValue;
                fixedValueDistribution { value %g; }
            }
        }
    }""" % (2*r))
open(p, "w").write(s)
x, y, z = (2 + 0.23)*dx, (2 + 0.11)*dx, z0 + 0.8*r
open(d + "/constant/kinematicCloudPositions", "w").write(
    "FoamFile { version 2.0; format ascii; class vectorField; "
    "object kinematicCloudPositions; }\n1\n(\n(%.12g %.12g %.12g)\n)\n" % (x, y, z))
PY
    local t0 t1 ok=0
    t0=$(date +%s.%N)
    if [ "$np" -gt 1 ]; then
        printf 'FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\nnumberOfSubdomains %s;\nmethod simple;\ncoeffs { n (1 1 %s); }\n' \
            "$np" "$np" > "$d/system/decomposeParDict"
        (cd "$d" && decomposePar > log.decomposePar 2>&1 \
            && mpirun -np "$np" sprayGranuleFoam -parallel > log.sprayGranuleFoam 2>&1) || ok=1
    else
        (cd "$d" && sprayGranuleFoam > log.sprayGranuleFoam 2>&1) || ok=1
    fi
    t1=$(date +%s.%N)
    python3 - "$d" "$z0" "$capR" <<'PY' || ok=1
import glob, os, re, sys
d, z0, r = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
roots = sorted(glob.glob(d + "/processor*")) or [d]
times = sorted((float(t), t) for t in os.listdir(roots[0])
               if re.match(r"^[0-9.e-]+$", t) and float(t) > 0)
with open(d + "/out.csv", "w") as f:
    f.write("t,depth_over_r,lateral_over_r,U_z\n")
    f.write("0,-0.8,0,0\n")
    for v, t in times:
        zs = []
        for root in roots:
            path = "%s/%s/lagrangian/kinematicCloud/positions" % (root, t)
            if os.path.exists(path):
                for m in re.finditer(r"^\(([^()]*)\)", open(path).read(), re.M):
                    zs.append(float(m.group(1).split()[2]))
        if len(zs) != 1:
            sys.exit("%d particles at t = %s, expected 1" % (len(zs), t))
        f.write("%g,%.10g,0,0\n" % (v, (z0 - zs[0])/r))
PY
    local method=sprayGranuleFoam
    [ "$np" -gt 1 ] && method="sprayGranuleFoamNp$np"
    echo "settle $d smooth $(python3 -c "print($dx/$capR)") $th $frac $method 1e-5 $(python3 -c "print(round($t1 - $t0, 3))")" \
        >> "${capManifest:-/dev/null}"
    [ $ok = 0 ] || echo "capillaryForce: sprayGranuleFoam failed in $d (see log.sprayGranuleFoam)"
    return $ok
}

# capPhaseChecks WORK CSV: beyond the distance band (cells of r/2: the band
# is 4 cells wide) a particle in the gas must see a negative depth and one in
# the liquid a positive one, for each depth method: the liquid-frame drag and
# eq. 16's wetness read the sign as out or in. One PASS/FAIL line and CSV row
# per method (its run time: the case's set-up and the driver's run, s);
# returns 1 on a failure.
capPhaseChecks() {
    local work="$1" csv="$2" m c z0 signs ok rc=0 t0 rt
    for m in distance linear interpolated; do
        c="$work/phases_$m"
        t0=$(date +%s.%N)
        z0=$(capCase "$c" smooth 0.5 60 0.45 $m 1e-5 1e-5) \
            && (cd "$c" && capillaryForceDriver -mode phases -z0 "$z0" \
                -diameter "$(python3 -c "print(2*$capR)")" -output out.csv \
                > log.capillaryForceDriver 2>&1)
        rt=$(python3 -c "print(round($(date +%s.%N) - $t0, 3))")
        signs=$(awk -F, 'NR > 1 { printf "%s:%s ", $1, ($3 < 0 ? "out" : "in") }' \
            "$c/out.csv" 2>/dev/null)
        ok=0; [ "$signs" = "gas:out liquid:in " ] && ok=1
        sgVerdict -csv "$csv" -runtime "$rt" "farPhaseSign_$m" $ok \
            "depth sign far from the surface: ${signs:-none}" || rc=1
    done
    return $rc
}
