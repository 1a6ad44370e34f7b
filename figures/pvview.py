"""pvview: open a result in ParaView through its XDMF sidecar and save a
picture; with --check, also compare what ParaView read with the HDF5 file.

    xvfb-run -a pvpython figures/pvview.py OUT.xdmf OUT.png [--check]

Debian's ParaView needs a display even for scripts: xvfb-run gives it a
virtual one.  The picture is the last time step (the end of a run, the
last swept value of a panel): the density over rho* (cool to warm, white
at 1) with the cluster-frame velocity as arrows.  --check (exit 1 on the
first disagreement): ParaView's time steps are the frames' t (a run) or the
snapshots' swept values (a panel); at each of them every block's point
arrays 'density' and 'density / rho*' are the HDF5 rho and rho / rho* of
the group named in the block's field data, its 'velocity' the HDF5 v with
a zero third component, its points the HDF5 x, and its field data V and E
the group's attributes.
"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple as pv


def blocks(data):
    """The datasets of a (possibly composite) data object."""
    if data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            yield it.GetCurrentDataObject()
            it.GoToNextItem()
    else:
        yield data


def array(ds, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    a = ds.GetPointData().GetArray(name)
    if a is None:
        raise AssertionError("no point array %r" % name)
    return vtk_to_numpy(a)


def field(ds, name):
    a = ds.GetFieldData().GetArray(name)
    return None if a is None else a.GetValue(0)


def group_of(h5, ds, t):
    """The HDF5 group a block came from: the one at time t whose V is the
    block's (the sidecar gives each grid its group's V, E, t, value)."""
    V, E = field(ds, "V"), field(ds, "E")
    found = []

    def visit(name, obj):
        if isinstance(obj, h5py.Group) and "x" in obj and "tri" in obj:
            at = [obj.attrs[k] for k in ("t", "value") if k in obj.attrs]
            if any(np.isclose(k, t, rtol=1e-12, atol=0) for k in at) and \
               obj.attrs["V"] == V and obj.attrs["E"] == E:
                found.append(obj)
    h5.visititems(visit)
    if not found:
        raise AssertionError("no group of the HDF5 file at %g with V = %r" % (t, V))
    return found[0]


def check(reader, xdmf, h5path):
    h5 = h5py.File(h5path, "r")
    times = list(reader.TimestepValues)
    keys = set()
    for name, obj in h5.items():
        if name == "frames":
            keys |= {float(g.attrs["t"]) for g in obj.values()}
        elif isinstance(obj, h5py.Group) and "param" in obj.attrs:
            keys |= {float(g.attrs["value"]) for g in obj.values()
                     if isinstance(g, h5py.Group) and "x" in g}
        elif isinstance(obj, h5py.Group) and "x" in obj:
            keys.add(float(obj.attrs["t"]))
    if sorted(keys) != sorted(times):
        raise AssertionError("time steps %s, the file's %s" % (times, sorted(keys)))
    n = 0
    for t in times:
        reader.UpdatePipeline(t)
        for ds in blocks(sm.Fetch(reader)):
            if ds is None or ds.GetNumberOfPoints() == 0:
                continue
            g = group_of(h5, ds, t)
            rho = g["rho"][:]
            assert np.array_equal(array(ds, "density"), rho), g.name
            rel = array(ds, "density / rho*")
            assert np.allclose(rel, rho / g.attrs["rho_star"], rtol=1e-15, atol=0), g.name
            v = array(ds, "velocity")
            assert v.shape == (len(rho), 3) and np.array_equal(v[:, :2], g["v"][:])
            assert not v[:, 2].any()
            from vtkmodules.util.numpy_support import vtk_to_numpy
            x = vtk_to_numpy(ds.GetPoints().GetData())
            assert np.array_equal(x[:, :2], g["x"][:]), g.name
            assert ds.GetNumberOfCells() == g["tri"].shape[0]
            n += 1
    print("pvview: %s: %d time steps, %d grids read by ParaView agree with %s"
          % (xdmf, len(times), n, os.path.basename(h5path)))
    return n


def picture(reader, png):
    t = reader.TimestepValues[-1] if reader.TimestepValues else 0.0
    view = pv.CreateView("RenderView")
    view.ViewSize = [1000, 800]
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    shown = pv.Show(reader, view)
    pv.ColorBy(shown, ("POINTS", "density / rho*"))
    lut = pv.GetColorTransferFunction("density / rho*")
    lut.ApplyPreset("Cool to Warm", True)
    shown.SetScalarBarVisibility(view, True)
    arrows = pv.Glyph(Input=reader, GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "velocity_cluster_frame"]
    arrows.ScaleArray = ["POINTS", "No scale array"]
    arrows.ScaleFactor = 0.08
    arrows.GlyphMode = "Every Nth Point"
    arrows.Stride = 3
    a = pv.Show(arrows, view)
    pv.ColorBy(a, None)
    a.AmbientColor = a.DiffuseColor = [0, 0, 0]
    view.ResetCamera()
    pv.Render(view)
    pv.SaveScreenshot(png, view, ImageResolution=[1000, 800])
    pv.Delete(arrows)
    pv.Delete(view)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        sys.stderr.write(__doc__)
        return 2
    xdmf, png = os.path.abspath(args[0]), args[1]
    # ParaView's XDMF readers resolve the HDF5 path against the sidecar's
    # directory only when the sidecar's name has one: hence abspath
    reader = pv.OpenDataFile(xdmf)
    if reader is None:
        print("pvview: %s: ParaView found no reader" % xdmf)
        return 1
    reader.UpdatePipelineInformation()
    if "--check" in argv:
        h5 = os.path.join(os.path.dirname(xdmf),
                          os.path.basename(xdmf)[:-len(".xdmf")] + ".h5")
        try:
            check(reader, xdmf, h5)
        except AssertionError as e:
            print("pvview: %s: ParaView and the HDF5 file disagree: %s" % (xdmf, e))
            return 1
    picture(reader, png)
    print("pvview: %s: picture %s" % (xdmf, png))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
