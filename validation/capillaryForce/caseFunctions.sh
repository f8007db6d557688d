# Functions of the capillary-force validation (bash; source after etc/bashrc).
# One case = a column of cubic cells with a frozen flat liquid surface and one
# particle of radius r = 10 um (Table 1), run by capillaryForceDriver.

capDir="${capDir:-$(cd "${BASH_SOURCE[0]%/*}" && pwd)}"
capR=1e-5            # particle radius [m]
capHeight=2e-4       # column height [m]

# capBuildDriver: build the driver (through the project's wmake lock)
capBuildDriver() {
    (cd "$capDir/capillaryForceDriver" \
        && flock "$SPRAYGRANULE_DIR/platforms/.wmake.lock" wmake) \
        > "$capDir/log.wmake" 2>&1 \
        || { echo "capillaryForce: building the driver failed, see $capDir/log.wmake"; return 1; }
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
    sed -e "s/@THETA@/$th/;s/@DEPTH@/$grad/" \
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
    echo "$mode $d $prof $dxr $th $frac $grad $dt $(python3 -c "print(round($t1 - $t0, 3))")" \
        >> "${capManifest:-/dev/null}"
    [ $ok = 0 ] || echo "capillaryForce: driver failed in $d (see log.capillaryForceDriver)"
    return $ok
}
