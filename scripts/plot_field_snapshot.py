#!/usr/bin/python3
"""Draws one field snapshot (docs/fields.md) as a PNG with gnuplot, for a machine without a
display: VTK reads the .vtu (python3-vtk9, with the system Python), gnuplot (gnuplot-nox)
fills every cell with the mean of its corners' values.

Usage: plot_field_snapshot.py SNAPSHOT.vtu OUT.png [--array sigma_zz_Pa] [--half-width 6]
                              [--depth 14] [--axles X1,X2,…]

Left: the centreline plane (x–z); right: the cross-section (y–z, |y| <= half width); both
down to --depth below the bedding surface. The array is shown in kPa (stress, Pa / 1000) or
mm (displacement z, m * 1000); the colour scale spans the values from the bedding surface
down, so the ballast and the sleepers, stressed far more under the rail seats, saturate.
--axles marks wheel positions (track x, m) above the centreline plane.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

ON_PLANE_M = 1e-4  # Float32 coordinates of one plane agree to 1e-6 m


def read(path, name):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    array = grid.GetPointData().GetArray(name)
    if array is None:
        sys.exit("%s has no point array %s" % (path, name))
    values = vtk_to_numpy(array).astype(float)
    if values.ndim == 2:
        values = values[:, 2]  # the z component of a vector
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    time = grid.GetFieldData().GetArray("TimeValue")
    return points, values, cells, (time.GetValue(0) if time else float("nan"))


def write_cells(path, points, values, cells, axes):
    """Each cell as a 2 x 2 gnuplot grid block, so that pm3d fills it alone."""
    with open(path, "w") as f:
        for c in cells:
            a, b, cc, d = c
            for row in ((a, b), (d, cc)):
                for i in row:
                    f.write("%.6g %.6g %.6g\n" % (points[i, axes[0]], points[i, axes[1]], values[i]))
                f.write("\n")
            f.write("\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vtu")
    ap.add_argument("png")
    ap.add_argument("--array", default="sigma_zz_Pa")
    ap.add_argument("--half-width", type=float, default=6.0, help="m of the section shown each side")
    ap.add_argument("--depth", type=float, default=1e9, help="m below the bedding surface shown")
    ap.add_argument("--axles", default="", help="track x (m) of the wheels to mark, comma-separated")
    a = ap.parse_args()
    points, values, cells, time = read(a.vtu, a.array)
    scale, unit = (1e-3, "kPa") if a.array.endswith("_Pa") else (1e3, "mm")
    values = values * scale
    extent = np.ptp(points[cells], axis=1)  # per cell: its spread in x, y, z
    y = points[cells][:, :, 1]
    centre = cells[(extent[:, 1] < ON_PLANE_M) & (np.abs(y).max(axis=1) < ON_PLANE_M)]
    section = cells[extent[:, 0] < ON_PLANE_M]
    section = section[np.abs(points[section][:, :, 1]).max(axis=1) <= a.half_width + ON_PLANE_M]
    centre = centre[points[centre][:, :, 2].min(axis=1) >= -a.depth - ON_PLANE_M]
    section = section[points[section][:, :, 2].min(axis=1) >= -a.depth - ON_PLANE_M]
    if len(centre) == 0 or len(section) == 0:
        sys.exit("%s: no centreline plane or no cross-section among its cells" % a.vtu)
    x_section = points[section[0][0], 0]
    shown = np.unique(np.concatenate([centre.ravel(), section.ravel()]))
    soil = shown[points[shown, 2] <= ON_PLANE_M]
    top = values[soil].max()
    with tempfile.TemporaryDirectory() as tmp:
        write_cells(os.path.join(tmp, "centre.dat"), points, values, centre, (0, 2))
        write_cells(os.path.join(tmp, "section.dat"), points, values, section, (1, 2))
        marks = "".join("set arrow from %s,1.4 to %s,0.7 lw 2 front\n" % (x, x)
                        for x in a.axles.split(",") if x.strip())
        label = a.array.replace("_Pa", "").replace("_m", "").replace("_", " ")
        script = """
set terminal pngcairo size 1400,560 font ",11"
set output '{png}'
set view map
set pm3d corners2color mean
set pm3d interpolate 4,4
set palette defined (0 '#fffff0', 0.25 '#fde68a', 0.5 '#f59e0b', 0.75 '#b91c1c', 1 '#3b0764')
set cbrange [0:{top:.6g}]
set cblabel '{label} ({unit}), compression positive'
unset key
set multiplot layout 1,2 title 't = {time:.3f} s'
set title 'centreline plane (y = 0)'
set xlabel 'x (m)'
set ylabel 'z (m), 0 = top of the bedding surface'
set size ratio -1
{marks}splot '{tmp}/centre.dat' using 1:2:3 with pm3d
unset arrow
set title 'cross-section at x = {xs:.2f} m'
set xlabel 'y (m), left positive'
splot '{tmp}/section.dat' using 1:2:3 with pm3d
unset multiplot
""".format(png=a.png, top=top, label=label, unit=unit, time=time, tmp=tmp, xs=x_section,
                   marks=marks)
        subprocess.run(["gnuplot"], input=script, text=True, check=True)


if __name__ == "__main__":
    main()
