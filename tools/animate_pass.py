"""Animation of one hole-forming pass, rendered by ParaView from the pass's VTK frames.

    pvpython tools/animate_pass.py DIR/DEVICE [--out FILE] [--slab 0.005] [--size 1280 720]
    xvfb-run -a pvpython tools/animate_pass.py ...        (on a machine without a display)

DIR/DEVICE is a pass folder of `clod holeform` run with `output.vtk_interval` > 0 (for example
`--set output.vtk_interval=0.02`), so that particles.pvd holds frames at that interval. Writes
FILE_NNNN.png, one picture per frame (default FILE: DIR/DEVICE/animation/pass), each a side view
of the slab |y - y_hole| < slab around the hole's centre plane: the particles coloured by layer
(upper blue, middle pink, lower yellow, as in the report), the punch and the jaw in grey, and the
time on the study's clock (DIR/metrics.json's layout.start_time added to the pass time). Join the
pictures into a film with, e.g., `ffmpeg -i FILE_%04d.png pass.mp4`. Needs Debian's paraview
(pvpython) and, without a display, xvfb.
"""
import argparse
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

from paraview import simple as pv

LAYERS = [(0, (0.91, 0.77, 0.28)), (1, (0.88, 0.48, 0.71)), (2, (0.23, 0.44, 0.82))]  # lower, middle, upper


def frames(pvd):
    """[(time, particles file, meshes file or None)] of a particles.pvd, in time order."""
    by_time = {}
    for d in ElementTree.parse(pvd).getroot().iter("DataSet"):
        entry = by_time.setdefault(float(d.get("timestep")), [None, None])
        entry[int(d.get("part", "0"))] = os.path.join(os.path.dirname(pvd), d.get("file"))
    return [(t, files[0], files[1]) for t, files in sorted(by_time.items())]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("pass_dir", help="a pass folder, DIR/DEVICE")
    parser.add_argument("--out", help="picture file prefix (default DIR/DEVICE/animation/pass)")
    parser.add_argument("--slab", type=float, default=None,
                        help="half width of the slab shown, m (default: the pass's section_half_width)")
    parser.add_argument("--size", type=int, nargs=2, default=[1280, 720], metavar=("W", "H"))
    args = parser.parse_args()

    device_dir = os.path.abspath(args.pass_dir)
    pvd = os.path.join(device_dir, "particles.pvd")
    metrics_file = os.path.join(os.path.dirname(device_dir), "metrics.json")
    if not os.path.exists(pvd) or not os.path.exists(metrics_file):
        sys.exit(f"animate_pass.py: {device_dir}: needs particles.pvd there and metrics.json beside it "
                 "(a pass folder of clod holeform)")
    with open(metrics_file) as f:
        metrics = json.load(f)
    device = os.path.basename(device_dir)
    offset = metrics["layout"]["start_time"]
    hole = metrics["layout"]["hole_centre"]
    slab = args.slab if args.slab is not None else \
        metrics["devices"].get(device, {}).get("velocity", {}).get("section_half_width", 0.005)
    series = frames(pvd)
    if len(series) < 3:
        sys.exit(f"animate_pass.py: {pvd} has {len(series)} frames: run the pass with "
                 "--set output.vtk_interval=0.02 (clod holeform) for an animation")
    out = args.out or os.path.join(device_dir, "animation", "pass")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)

    view = pv.CreateView("RenderView")
    view.ViewSize = args.size
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0  # ParaView >= 5.10: keep the white background
    except AttributeError:
        pass
    text = pv.Text()
    text_display = pv.Show(text, view)
    text_display.Color = [0.0, 0.0, 0.0]
    text_display.FontSize = 14
    text_display.WindowLocation = "Upper Left Corner"
    shown = []
    for k, (t, particles_file, meshes_file) in enumerate(series):
        for source in shown:
            pv.Delete(source)
        shown = []
        particles = pv.XMLUnstructuredGridReader(FileName=[particles_file])
        # The slab around the hole's centre plane, then one coloured set per layer.
        near = pv.Clip(Input=particles, ClipType="Plane")
        near.ClipType.Origin = [0.0, hole[1] - slab, 0.0]
        near.ClipType.Normal = [0.0, 1.0, 0.0]
        near.Invert = 0
        slab_part = pv.Clip(Input=near, ClipType="Plane")
        slab_part.ClipType.Origin = [0.0, hole[1] + slab, 0.0]
        slab_part.ClipType.Normal = [0.0, -1.0, 0.0]
        slab_part.Invert = 0
        shown += [particles, near, slab_part]
        for tag, colour in LAYERS:
            layer = pv.Threshold(Input=slab_part, Scalars=["POINTS", "tag"])
            try:
                layer.LowerThreshold, layer.UpperThreshold = tag - 0.5, tag + 0.5
            except AttributeError:
                layer.ThresholdRange = [tag - 0.5, tag + 0.5]  # ParaView < 5.10
            display = pv.Show(layer, view)
            display.SetRepresentationType("Point Gaussian")
            display.ScaleByArray = 1
            display.SetScaleArray = ["POINTS", "radius"]
            display.GaussianRadius = 1.0
            display.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
            pv.ColorBy(display, None)
            display.AmbientColor = display.DiffuseColor = list(colour)
            shown.append(layer)
        if meshes_file:
            meshes = pv.XMLPolyDataReader(FileName=[meshes_file])
            display = pv.Show(meshes, view)
            pv.ColorBy(display, None)
            display.DiffuseColor = [0.35, 0.35, 0.35]
            display.Opacity = 0.6
            shown.append(meshes)
        text.Text = (f"{device}: t = {t + offset:.3f} s (study clock), pass time {t:.3f} s; "
                     f"a slab of +-{1e3 * slab:.0f} mm about the hole's centre plane")
        if k == 0:
            # Side view along +y, framed on the hole: 100 mm either side, the bed's depth and above.
            view.CameraPosition = [hole[0], hole[1] - 1.0, 0.6 * hole[2]]
            view.CameraFocalPoint = [hole[0], hole[1], 0.6 * hole[2]]
            view.CameraViewUp = [0.0, 0.0, 1.0]
            view.CameraParallelProjection = 1
            view.CameraParallelScale = 0.07
        pv.SaveScreenshot(f"{out}_{k:04d}.png", view, ImageResolution=args.size)
    print(f"animate_pass.py: {len(series)} pictures {out}_0000.png ... {out}_{len(series) - 1:04d}.png")


if __name__ == "__main__":
    main()
