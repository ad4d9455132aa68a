#!/usr/bin/python3
"""End-to-end checks of the outputs (tests/output/CMakeLists.txt runs each step):

  check_output.py STEP --granoo G --cooker C --plot P --input Output.inp --work DIR

  run     cooks DIR/cylinder.gdd (lattice cylinder, ~400 elements) and runs Output.inp on it:
          SaveDomain, SaveVTK and SaveHDF5 frames of the same states, and Sensors.txt
  vtk     the .pvd lists the frames with the times of the .gdd frames; each .vtu, read by VTK's
          vtkXMLUnstructuredGridReader, has N points and N + M cells (N vertices, then M lines
          joining the bond's two elements) and the fields of `granoo dump` of the same frame
  export  `granoo export` of one .gdd gives a .vtu byte-identical to the plugin's frame, and of
          several a .pvd of them
  hdf5    the HDF5 file read with h5py matches the .gdd frames (positions to 1e-12 relative) and
          its /sensors the columns of Sensors.txt; every dataset has units and a description
  crash   a run killed (SIGKILL) after a few SaveHDF5 frames leaves a .part file that h5py
          reads, every series holding the same whole number of frames, each frame the state of
          its iteration (time = iteration x dt)
  plot    granoo-plot makes PNGs from Sensors.txt and from the HDF5 file: valid, not one colour
  render  granoo render gives the requested size; the silhouette of the spheres covers the
          pixels that the union of their projected discs covers (computed here), within 3 %
Exit 77 (CTest SKIP_RETURN_CODE) when a Python module a step needs is missing.
"""
import argparse
import csv
import io
import os
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

SKIP = 77


def fail(message):
    sys.stderr.write("FAILED: " + message + "\n")
    sys.exit(1)


def need(module):
    try:
        return __import__(module)
    except ImportError:
        sys.stderr.write("SKIPPED: the Python module '%s' is missing\n" % module)
        sys.exit(SKIP)


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        fail("%s exited with %d:\n%s%s" % (" ".join(command), result.returncode, result.stdout,
                                           result.stderr))
    return result.stdout


def dump(args, gdd, bonds=False):
    rows = list(csv.DictReader(io.StringIO(run([args.granoo, "dump", gdd] +
                                               (["--bonds"] if bonds else [])))))
    return rows


def close(a, b, rel, what, scale=None):
    """|a - b| <= rel * max(|b|, scale)."""
    ref = max(abs(b), scale if scale is not None else 0.0)
    if not abs(a - b) <= rel * ref and a != b:
        fail("%s: %r vs %r (relative tolerance %g)" % (what, a, b, rel))


def frames(args):
    """The SaveDomain frames of the run, in iteration order."""
    out = os.path.join(args.work, "Results")
    names = sorted(f for f in os.listdir(out) if f.startswith("Frame_") and f.endswith(".gdd"))
    if len(names) != 3:
        fail("expected 3 .gdd frames (iterations 0, 200, 400), found %s" % names)
    return [os.path.join(out, n) for n in names]


def info(args, gdd):
    import json
    return json.loads(run([args.granoo, "info", gdd, "--json"]))


def step_run(args):
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    sample = os.path.join(args.work, "cylinder.gdd")
    run([args.cooker, "lattice", "cylinder", "--length", "0.01", "--radius", "0.0025", "--count",
         "400", "--out", sample])
    run([args.granoo, "run", args.input, "-D", "sample=" + sample, "-D",
         "out=" + os.path.join(args.work, "Results"), "--threads", "1", "--quiet"])


def check_vtu(args, vtk, path, gdd):
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    elements, bonds = dump(args, gdd), dump(args, gdd, bonds=True)
    n, m = len(elements), len(bonds)
    if grid.GetNumberOfPoints() != n or grid.GetNumberOfCells() != n + m:
        fail("%s: %d points and %d cells, expected %d and %d + %d" %
             (path, grid.GetNumberOfPoints(), grid.GetNumberOfCells(), n, n, m))
    points = vtk_to_numpy(grid.GetPoints().GetData())
    pd, cd = grid.GetPointData(), grid.GetCellData()
    arrays = {name: vtk_to_numpy(pd.GetArray(name)) for name in
              ("Radius", "Velocity", "AngularVelocity", "Displacement")}
    for i, e in enumerate(elements):
        for c, key in enumerate("xyz"):
            close(points[i][c], float(e[key]), 1e-15, "%s point %d %s" % (path, i, key), 1e-3)
            close(arrays["Velocity"][i][c], float(e["v" + key]), 1e-15, "velocity", 1e-300)
            close(arrays["AngularVelocity"][i][c], float(e["w" + key]), 1e-15, "angular velocity",
                  1e-300)
        close(arrays["Radius"][i], float(e["radius"]), 1e-15, "radius")
    sets = sorted({s for e in elements for s in e["sets"].split(";") if s})
    for s in sets:
        values = pd.GetArray("Set_" + s)
        if values is None:
            fail("%s has no point array Set_%s" % (path, s))
        member = vtk_to_numpy(values)
        for i, e in enumerate(elements):
            if member[i] != (s in e["sets"].split(";")):
                fail("%s: element %d in set %s: %d" % (path, i, s, member[i]))
    kinds, types = vtk_to_numpy(cd.GetArray("CellKind")), []
    axial, ratio = vtk_to_numpy(cd.GetArray("AxialForce")), vtk_to_numpy(cd.GetArray("StressRatio"))
    broken = vtk_to_numpy(cd.GetArray("Broken"))
    for k in range(n):
        cell = grid.GetCell(k)
        if cell.GetCellType() != vtk.VTK_VERTEX or cell.GetPointId(0) != k or kinds[k] != 0:
            fail("%s: cell %d is not the vertex of element %d" % (path, k, k))
    for k, b in enumerate(bonds):
        cell = grid.GetCell(n + k)
        ends = (cell.GetPointId(0), cell.GetPointId(1))
        if cell.GetCellType() != vtk.VTK_LINE or ends != (int(b["first"]), int(b["second"])):
            fail("%s: cell %d is not the line of bond %d (%s)" % (path, n + k, k, ends))
        close(axial[n + k], float(b["axial_force"]), 1e-15, "axial force of bond %d" % k, 1e-300)
        close(ratio[n + k], float(b["stress_ratio"]), 1e-15, "stress ratio of bond %d" % k, 1e-300)
        if broken[n + k] != int(b["broken"]) or kinds[n + k] != 1:
            fail("%s: bond %d broken %d, dump says %s" % (path, k, broken[n + k], b["broken"]))
    time = vtk_to_numpy(grid.GetFieldData().GetArray("TimeValue"))[0]
    return points, arrays["Displacement"], int(broken.sum()), time


def step_vtk(args):
    vtk = need("vtk")
    out = os.path.join(args.work, "Results")
    collection = ET.parse(os.path.join(out, "Frame.pvd")).getroot()
    datasets = collection.findall("./Collection/DataSet")
    gdds = frames(args)
    if len(datasets) != len(gdds):
        fail("Frame.pvd lists %d frames, expected %d" % (len(datasets), len(gdds)))
    first = None
    for dataset, gdd in zip(datasets, gdds):
        path = os.path.join(out, dataset.get("file"))
        points, displacement, broken, time = check_vtu(args, vtk, path, gdd)
        clock = info(args, gdd)
        close(float(dataset.get("timestep")), clock["time"], 1e-15, "pvd time of " + path, 1e-300)
        close(time, clock["time"], 1e-15, "TimeValue of " + path, 1e-300)
        if first is None:
            first = points
        # Displacement: the position minus that of the first frame (the run's initial state).
        for i in range(len(points)):
            for c in range(3):
                close(displacement[i][c], points[i][c] - first[i][c], 1e-9,
                      "displacement of element %d" % i, 1e-12)
        print("%s: %d points, %d broken bonds, max |displacement| %.3g m" %
              (os.path.basename(path), len(points), broken, abs(displacement).max()))
    # The last frame must show the run's physics (the pull breaks bonds and moves elements):
    # otherwise the comparisons above could pass on zeroed arrays.
    if broken == 0 or abs(displacement).max() < 1e-6:
        fail("the last frame has no broken bond or no displacement: the test run is too gentle")


def step_export(args):
    vtk = need("vtk")
    gdds = frames(args)
    target = os.path.join(args.work, "export", "last")
    os.makedirs(os.path.dirname(target), exist_ok=True)
    run([args.granoo, "export", gdds[-1], "--vtk", target])
    plugin = gdds[-1][:-4] + ".vtu"
    with open(target + ".vtu", "rb") as a, open(plugin, "rb") as b:
        if a.read() != b.read():
            fail("granoo export of %s differs from the SaveVTK frame %s" % (gdds[-1], plugin))
    check_vtu(args, vtk, target + ".vtu", gdds[-1])
    series = os.path.join(args.work, "export", "series")
    run([args.granoo, "export"] + gdds + ["--vtk", series])
    datasets = ET.parse(series + ".pvd").getroot().findall("./Collection/DataSet")
    if [d.get("file") for d in datasets] != ["series_%08d.vtu" % i for i in (0, 200, 400)]:
        fail("series.pvd lists %s" % [d.get("file") for d in datasets])
    for d in datasets:
        check_vtu(args, vtk, os.path.join(args.work, "export", d.get("file")),
                  gdds[[0, 200, 400].index(int(d.get("file")[7:15]))])


def step_hdf5(args):
    h5py = need("h5py")
    out = os.path.join(args.work, "Results")
    path = os.path.join(out, "Frames.h5")
    if os.path.exists(path + ".part"):
        fail("the temporary %s.part is left after the run" % path)
    gdds = frames(args)
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                for attribute in ("units", "description"):
                    if attribute not in obj.attrs:
                        fail("dataset /%s has no '%s' attribute" % (name, attribute))
        f.visititems(visit)
        if f["time"].shape != (3,) or list(f["iteration"][()]) != [0, 200, 400]:
            fail("frames: time %s, iterations %s" % (f["time"].shape, list(f["iteration"][()])))
        position, orientation = f["elements/position"][()], f["elements/orientation"][()]
        velocity, spin = f["elements/velocity"][()], f["elements/angular_velocity"][()]
        broken, axial = f["bonds/broken"][()], f["bonds/axial_force"][()]
        radius, first = f["elements/radius"][()], f["bonds/first"][()]
        for t, gdd in enumerate(gdds):
            close(f["time"][t], info(args, gdd)["time"], 1e-15, "time of frame %d" % t, 1e-300)
            elements, bonds = dump(args, gdd), dump(args, gdd, bonds=True)
            if position.shape[1] != len(elements) or broken.shape[1] != len(bonds):
                fail("frame %d: %d elements, %d bonds in HDF5; %d, %d in %s" %
                     (t, position.shape[1], broken.shape[1], len(elements), len(bonds), gdd))
            for i, e in enumerate(elements):
                for c, key in enumerate("xyz"):
                    close(position[t, i, c], float(e[key]), 1e-12, "position", 1e-3)
                    close(velocity[t, i, c], float(e["v" + key]), 1e-12, "velocity", 1e-300)
                    close(spin[t, i, c], float(e["w" + key]), 1e-12, "angular velocity", 1e-300)
                for c, key in enumerate(("qw", "qx", "qy", "qz")):
                    close(orientation[t, i, c], float(e[key]), 1e-12, "orientation", 1.0)
                close(radius[i], float(e["radius"]), 1e-15, "radius")
            for k, b in enumerate(bonds):
                if broken[t, k] != int(b["broken"]) or first[k] != int(b["first"]):
                    fail("frame %d bond %d: broken %d, first %d; dump %s" %
                         (t, k, broken[t, k], first[k], b))
                close(axial[t, k], float(b["axial_force"]), 1e-12, "axial force", 1e-300)
        with open(os.path.join(out, "Sensors.txt")) as s:
            rows = list(csv.reader(s, delimiter="\t"))
        for c, header in enumerate(rows[0]):
            name, unit = header[:header.index("[")], header[header.index("[") + 1:-1]
            dataset = f["sensors/" + name]
            values = [float(r[c]) for r in rows[1:]]
            stored = dataset.attrs["units"]
            stored = stored.decode() if isinstance(stored, bytes) else stored
            if list(dataset[()]) != values or stored != unit:
                fail("/sensors/%s [%s] differs from the column %s of Sensors.txt" %
                     (name, stored, header))
    print("%s: 3 frames of %d elements and %d bonds match the .gdd frames" %
          (path, position.shape[1], broken.shape[1]))


def step_crash(args):
    h5py = need("h5py")
    import time
    out = os.path.join(args.work, "Crash")
    part = os.path.join(out, "Frames.h5.part")
    shutil.rmtree(out, ignore_errors=True)
    sample = os.path.join(args.work, "cylinder.gdd")
    # 500 frames (about 1.7 GB, within the run's disk check), killed after the fourth.
    process = subprocess.Popen([args.granoo, "run", args.input, "-D", "sample=" + sample, "-D",
                                "out=" + out, "-D", "iterations=10000", "-D", "every=20",
                                "--threads", "1", "--quiet"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        # Wait until a few frames are on disk (Frame_<iteration>.gdd are saved next to them).
        deadline = time.time() + 60
        while time.time() < deadline and process.poll() is None:
            names = os.listdir(out) if os.path.isdir(out) else []
            if len([n for n in names if n.endswith(".gdd")]) >= 4:
                break
            time.sleep(0.05)
        if process.poll() is not None:
            fail("the run ended by itself (exit %d) before it could be killed" % process.returncode)
    finally:
        process.kill()
        process.wait()
    if not os.path.exists(part) or os.path.exists(part[:-5]):
        fail("after a kill the run should leave %s and no final file" % part)
    with h5py.File(part, "r") as f:
        frames = f["time"].shape[0]
        shapes = {name: f[name].shape[0] for name in ("iteration", "elements/position",
                                                      "elements/velocity", "bonds/broken")}
        if frames < 1 or any(n != frames for n in shapes.values()):
            fail("%s: %d times but frames %s" % (part, frames, shapes))
        iterations, times = f["iteration"][()], f["time"][()]
        dt = info(args, os.path.join(out, "Frame_00000020.gdd"))["time"] / 20
        for k in range(frames):
            if iterations[k] != 20 * k:
                fail("frame %d is iteration %d, expected %d" % (k, iterations[k], 20 * k))
            close(times[k], iterations[k] * dt, 1e-12, "time of frame %d" % k, 1e-300)
        position = f["elements/position"][frames - 1]
        if not (abs(position).max() > 1e-3):
            fail("the last frame's positions are not the sample's: max |x| %g" % abs(position).max())
    print("%s: readable after SIGKILL, %d frames" % (part, frames))


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        fail("%s is not a PNG" % path)
    return struct.unpack(">II", head[16:24])


def pixels(path):
    need("matplotlib")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    return matplotlib.image.imread(path)[:, :, :3]


def step_plot(args):
    need("matplotlib")
    sensors = os.path.join(args.work, "Results", "Sensors.txt")
    listing = run([args.plot, sensors, "--list"])
    if "Energy_Kinetic" not in listing or "Support_ForceX" not in listing:
        fail("granoo-plot --list shows:\n" + listing)
    pictures = [(os.path.join(args.work, "energy.png"),
                 [sensors, "--x", "Time", "--y", "Energy_Kinetic", "Energy_Tension"]),
                (os.path.join(args.work, "load.png"),
                 [sensors, "--x", "xMax_DisplacementX", "--y", "Support_ForceX"])]
    if __import__("importlib").util.find_spec("h5py"):
        pictures.append((os.path.join(args.work, "broken.png"),
                         [os.path.join(args.work, "Results", "Frames.h5"), "--y", "Global_BrokenBonds"]))
    for png, command in pictures:
        run([args.plot] + command + ["--out", png])
        width, height = png_size(png)
        image = pixels(png)
        if width < 100 or height < 100 or os.path.getsize(png) < 2000:
            fail("%s is %dx%d, %d bytes" % (png, width, height, os.path.getsize(png)))
        if (image.reshape(-1, 3) == image.reshape(-1, 3)[0]).all():
            fail("%s is one colour" % png)
        print("%s: %dx%d" % (png, width, height))
    bad = subprocess.run([args.plot, sensors, "--y", "Energy_Kinetik", "--out", "x.png"],
                         capture_output=True, text=True)
    if bad.returncode == 0 or "Energy_Kinetic" not in bad.stderr:
        fail("a misspelt column should fail with a suggestion:\n" + bad.stderr)


def step_render(args):
    np = need("numpy")
    sample = os.path.join(args.work, "cylinder.gdd")
    png = os.path.join(args.work, "render.png")
    width, height = 320, 200
    run([args.granoo, "render", sample, "--out", png, "--view", "z", "--size", "%dx%d" % (width, height)])
    if png_size(png) != (width, height):
        fail("%s is %s, expected %dx%d" % (png, png_size(png), width, height))
    image = pixels(png)
    covered = (image < 0.99).any(axis=2)
    # The union of the projected discs on the same pixel grid (view z: x right, y up; the
    # bounding box with radii scaled to 90 % of the picture and centred, as render --help says).
    rows = dump(args, sample)
    x = np.array([float(r["x"]) for r in rows])
    y = np.array([float(r["y"]) for r in rows])
    r = np.array([float(r["radius"]) for r in rows])
    low_x, high_x, low_y, high_y = (x - r).min(), (x + r).max(), (y - r).min(), (y + r).max()
    scale = 0.9 * min(width / (high_x - low_x), height / (high_y - low_y))
    px = width / 2 + scale * (x - (low_x + high_x) / 2)
    py = height / 2 - scale * (y - (low_y + high_y) / 2)
    gx, gy = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    union = np.zeros((height, width), dtype=bool)
    for cx, cy, cr in zip(px, py, r * scale):
        union |= (gx - cx) ** 2 + (gy - cy) ** 2 <= cr * cr
    mismatch = (covered != union).sum() / union.sum()
    print("render: %d of %d pixels covered (%.1f %%), %.2f %% differ from the disc union" %
          (covered.sum(), covered.size, 100 * covered.mean(), 100 * mismatch))
    if union.mean() < 0.2 or mismatch > 0.03:
        fail("the silhouette differs from the projected discs on %.1f %% of them" % (100 * mismatch))
    # Colouring by a set: the face xMin (view z: x to the right) is orange, on the left.
    run([args.granoo, "render", sample, "--out", png, "--view", "z", "--color-by", "set:xMin",
         "--size", "%dx%d" % (width, height)])
    image = pixels(png)
    orange = (image[:, :, 0] > image[:, :, 2] + 0.3)
    columns = np.nonzero(orange.any(axis=0))[0]
    if len(columns) == 0 or columns.max() > width / 4:
        fail("set:xMin is not drawn in orange at the left end (columns %s)" % columns[:5])
    # A tool plane 0.1 mm below the sample (normal +y), seen edge-on along z: a dark line across
    # the picture at its projected height; seen from (1,-1,1), from below, it tints the picture.
    plane_dir = os.path.join(args.work, "plane")
    inp = os.path.join(args.work, "plane.inp")
    below = low_y - 1e-4
    with open(inp, "w") as f:
        f.write('<GranOO Version="1.0">\n <SampleFile File="%s"/>\n'
                ' <ComputeProblem TotIteration="1" OutDir="%s" TimeStep="1e-9"/>\n'
                ' <PreProcessing><PlugIn Id="CreatePlane" Set="Tool" PointY="%.17g" '
                'NormalY="1"/></PreProcessing>\n'
                ' <Processing><PlugIn Id="SaveDomain" Name="Plane"/></Processing>\n</GranOO>\n'
                % (sample, plane_dir, below))
    run([args.granoo, "run", inp, "--quiet"])
    framed = os.path.join(plane_dir, "Plane_00000000.gdd")
    run([args.granoo, "render", framed, "--out", png, "--view", "z", "--size",
         "%dx%d" % (width, height)])
    image = pixels(png)
    row = int(height / 2 - scale * (below - (low_y + high_y) / 2))
    dark = (image.max(axis=2) < 0.35)
    rows = np.nonzero(dark.mean(axis=1) > 0.95)[0]
    if len(rows) == 0 or abs(rows.mean() - row) > 1:
        fail("the edge-on plane is not the line at row %d (dark rows %s)" % (row, rows[:5]))
    run([args.granoo, "render", framed, "--out", png, "--view", "iso", "--size",
         "%dx%d" % (width, height)])
    corner = pixels(png)[2, 2]
    if not (corner[2] > corner[0] + 0.1):
        fail("seen from below, the plane does not tint the background blue: %s" % corner)
    print("render: the tool plane is the line at row %d edge-on and tints the view from below"
          % row)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("step", choices=["run", "vtk", "export", "hdf5", "crash", "plot", "render"])
    for option in ("--granoo", "--cooker", "--plot", "--input", "--work"):
        parser.add_argument(option, required=True)
    args = parser.parse_args()
    globals()["step_" + args.step](args)


if __name__ == "__main__":
    main()
