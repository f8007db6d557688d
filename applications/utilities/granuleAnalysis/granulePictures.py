#!/usr/bin/env pvbatch
"""Headless ParaView pictures of a granule (pvbatch, Debian paraview).

    xvfb-run -a pvbatch granulePictures.py <case> [--time T] [--slab N]
        [--alpha alpha.water] [--size 900]

Needs granuleAnalysis to have run at the time (it reads
<case>/postProcessing/granuleAnalysis/<time>/particles.csv: centres,
diameters, local solid fraction V_p/V_voronoi). Writes to the same folder:

  slab.png   the paper's fig. 4 view: the particles whose centres lie in a
             slab N particle diameters thick (default 2) through the centre
             of mass, normal to z, as spheres of their diameter coloured by
             local solid fraction (wall-cut Voronoi cells grey), seen along z;
  view3d.png the whole granule in 3D, cut open by the plane x = centre
             (the half x > centre removed), with the liquid surface
             alpha = 0.5 (the field given by --alpha, read by ParaView's
             OpenFOAM reader) when the case has that field at the time.

Debian's ParaView renders through X: without a display run it under
xvfb-run (Debian xvfb), as above.
"""
import argparse
import csv
import os
import sys
import tempfile

from paraview.simple import (  # noqa: E402
    Clip, ColorBy, Contour, CSVReader, GetActiveViewOrCreate,
    GetColorTransferFunction, GetScalarBar, Glyph, Hide, OpenFOAMReader,
    Render, SaveScreenshot, Show, TableToPoints)


def parse():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--time", default=None,
                    help="time folder (default: the latest analysed)")
    ap.add_argument("--slab", type=float, default=2.0,
                    help="slab thickness in particle diameters")
    ap.add_argument("--alpha", default="alpha.water")
    ap.add_argument("--size", type=int, default=900)
    return ap.parse_args()


def latest_time(out_root):
    times = []
    for d in os.listdir(out_root):
        try:
            times.append((float(d), d))
        except ValueError:
            pass
    if not times:
        sys.exit("granulePictures: no analysed time in %s (run granuleAnalysis)"
                 % out_root)
    return max(times)[1]


def summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        s = next(csv.DictReader(f))
    c = [float(s["centreX"]), float(s["centreY"]), float(s["centreZ"])]
    return s, c


def particles(folder):
    reader = CSVReader(FileName=[os.path.join(folder, "particles.csv")])
    pts = TableToPoints(Input=reader, XColumn="x", YColumn="y", ZColumn="z")
    return pts


def spheres(source, size_array="d"):
    g = Glyph(Input=source, GlyphType="Sphere")
    g.ScaleArray = ["POINTS", size_array]
    g.ScaleFactor = 1.0
    g.GlyphMode = "All Points"
    g.GlyphType.ThetaResolution = 12
    g.GlyphType.PhiResolution = 12
    g.GlyphType.Radius = 0.5          # scaled by d: a sphere of diameter d
    return g


def cut_open(source, c):
    """Keep the half x < c[0]: the plane x = c[0] cuts the granule open."""
    half = Clip(Input=source, ClipType="Plane")
    half.ClipType.Origin = c
    half.ClipType.Normal = [1, 0, 0]
    try:
        half.Invert = 1
    except AttributeError:
        pass
    return half


def colour(display, view, title):
    ColorBy(display, ("POINTS", "localSolidFraction"))
    lut = GetColorTransferFunction("localSolidFraction")
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(0.0, 0.75)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]


def new_view(size):
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [size, size]
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def main():
    a = parse()
    root = os.path.join(a.case, "postProcessing", "granuleAnalysis")
    if not os.path.isdir(root):
        sys.exit("granulePictures: no %s (run granuleAnalysis first)" % root)
    t = a.time if a.time else latest_time(root)
    folder = os.path.join(root, t)
    s, c = summary(folder)
    view = new_view(a.size)

    # Slab: |z - zc| <= slab*d/2, d the mean diameter. Selected here, not
    # by a ParaView threshold: the points of a CSV table have no cells
    with open(os.path.join(folder, "particles.csv")) as f:
        rows = list(csv.DictReader(f))
    dmean = sum(float(r["d"]) for r in rows) / len(rows)
    half_width = 0.5 * a.slab * dmean
    slab_csv = os.path.join(tempfile.mkdtemp(), "slab.csv")
    with open(slab_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            if abs(float(r["z"]) - c[2]) <= half_width:
                w.writerow(r)
    slab = TableToPoints(Input=CSVReader(FileName=[slab_csv]),
                         XColumn="x", YColumn="y", ZColumn="z")
    pts = particles(folder)
    balls = spheres(slab)
    disp = Show(balls, view)
    colour(disp, view, "Vp/Vvoronoi")
    view.CameraPosition = [c[0], c[1], c[2] + 20 * float(s["outerRadius"])]
    view.CameraFocalPoint = c
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(os.path.join(folder, "slab.png"), view,
                   ImageResolution=[a.size, a.size])
    print("granulePictures: wrote %s" % os.path.join(folder, "slab.png"))
    Hide(balls, view)

    # 3D: the granule cut open at x = xc, and the liquid surface
    balls3 = spheres(cut_open(pts, c))
    disp3 = Show(balls3, view)
    colour(disp3, view, "Vp/Vvoronoi")

    fields = []
    if os.path.isdir(os.path.join(a.case, "constant", "polyMesh")):
        foam = os.path.join(a.case, os.path.basename(
            os.path.abspath(a.case)) + ".foam")
        if not os.path.exists(foam):
            open(foam, "a").close()
        reader = OpenFOAMReader(FileName=foam)
        reader.MeshRegions = ["internalMesh"]
        fields = list(reader.CellArrays)
    if a.alpha in fields:
        reader.CellArrays = [a.alpha]
        reader.UpdatePipeline(float(t))
        surf = Contour(Input=reader, ContourBy=["POINTS", a.alpha],
                       Isosurfaces=[0.5])
        # Cut open like the particles, so that they show through
        surf = cut_open(surf, c)
        sdisp = Show(surf, view)
        try:
            ColorBy(sdisp, None)
        except RuntimeError:
            # An empty surface (no cell above 0.5 left at the end of the
            # drying) has no array association to clear
            pass
        sdisp.DiffuseColor = [0.2, 0.7, 0.3]
        sdisp.Opacity = 0.35
        print("granulePictures: liquid surface %s = 0.5 at t = %s"
              % (a.alpha, t))
    else:
        print("granulePictures: no field %s in %s: 3D view without the"
              " liquid surface" % (a.alpha, a.case))
    R = float(s["outerRadius"])
    # From the side of the removed half, onto the cut face
    view.CameraPosition = [c[0] + 4 * R, c[1] - 2 * R, c[2] + 2 * R]
    view.CameraFocalPoint = c
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(os.path.join(folder, "view3d.png"), view,
                   ImageResolution=[a.size, a.size])
    print("granulePictures: wrote %s" % os.path.join(folder, "view3d.png"))


if __name__ == "__main__":
    main()
