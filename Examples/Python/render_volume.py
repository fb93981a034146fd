"""Volume rendering of an unstructured grid with stochastic projected
tetrahedra, from Python, with or without an X server.

Reads a grid (.vtu, or legacy .vtk), shows one point array through
vtkStochasticTetrahedraMapper with a colour map and an opacity ramp over the
array's range, renders a few times with progressive refinement (each render
adds --repetitions repetitions to the same ensemble), writes the image as a
PNG and the ensemble mean as a numpy array (.npy, float32, rows x columns x
RGBA: premultiplied colour and coverage).

    /usr/bin/python3 render_volume.py GRID.vtu [--array NAME] [--size 256]
        [--renders 4] [--repetitions 8] [--output volume.png]

With build/lib/python3/dist-packages (or the installed package) on
PYTHONPATH. Without DISPLAY the window is an OSMesa window (llvmpipe, no X
server needed): import vtkspt before anything else from VTK's rendering.
"""
import argparse
import os

import vtkspt  # first: with no X server it prepares the OSMesa window

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer,
                                         vtkRenderWindow, vtkVolume, vtkVolumeProperty,
                                         vtkWindowToImageFilter)


def read_grid(path):
    reader = vtkUnstructuredGridReader() if path.endswith(".vtk") else vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfCells() == 0:
        raise SystemExit("no cells read from %s" % path)
    return grid


def transfer_functions(low, high, unit_distance):
    """Blue to yellow, opacity rising with the value: the model's colour and
    the opacity of a slab unit_distance thick (docs/model.md section 2)."""
    color = vtkColorTransferFunction()
    color.AddRGBPoint(low, 0.1, 0.2, 0.8)
    color.AddRGBPoint(0.5 * (low + high), 0.2, 0.8, 0.6)
    color.AddRGBPoint(high, 1.0, 0.9, 0.2)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(low, 0.0)
    opacity.AddPoint(high, 0.6)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(unit_distance)
    return prop


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("grid")
    parser.add_argument("--array", help="point array to show (default: the first)")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--renders", type=int, default=4)
    parser.add_argument("--repetitions", type=int, default=8, help="repetitions added per render")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--output", default="volume.png")
    args = parser.parse_args()

    grid = read_grid(args.grid)
    name = args.array or grid.GetPointData().GetArrayName(0)
    array = grid.GetPointData().GetArray(name)
    if array is None:
        raise SystemExit("%s has no point array %r" % (args.grid, name))
    grid.GetPointData().SetActiveScalars(name)
    low, high = array.GetRange()
    # A unit distance of 1 % of the diagonal: opaque enough to show the inside.
    prop = transfer_functions(low, high, 0.01 * grid.GetLength())

    mapper = vtkspt.vtkStochasticTetrahedraMapper()
    mapper.SetInputData(grid)
    mapper.SetRepetitionCount(args.repetitions)
    mapper.ProgressiveRefinementOn()  # the default: each still render adds to the ensemble
    mapper.SetSeed(args.seed)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(30)
    renderer.GetActiveCamera().Elevation(20)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()  # the OSMesa window when there is no X server
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)

    for _ in range(args.renders):
        window.Render()
        print("render: %d repetitions in the image" % mapper.GetAccumulatedRepetitionCount())

    # The window as rendered: by default vtkWindowToImageFilter renders once
    # more, which touches the camera and so starts the ensemble afresh.
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ShouldRerenderOff()
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()

    ensemble = vtkImageData()
    if not mapper.GetLastImage(ensemble):
        raise SystemExit("the mapper has not rendered")
    if mapper.GetAccumulatedRepetitionCount() != args.renders * args.repetitions:
        raise SystemExit("the ensemble was restarted: %d repetitions"
                         % mapper.GetAccumulatedRepetitionCount())
    columns, rows, _ = ensemble.GetDimensions()
    mean = vtk_to_numpy(ensemble.GetPointData().GetArray("RGBA")).reshape(rows, columns, 4)
    mean_file = os.path.splitext(args.output)[0] + ".npy"
    numpy.save(mean_file, mean)
    covered = mean[..., 3] > 0.01
    print("wrote %s and %s (%s %s); %.1f %% of the pixels covered, mean RGBA there %s"
          % (args.output, mean_file, mean.dtype, mean.shape, 100.0 * covered.mean(),
             numpy.array2string(mean[covered].mean(axis=0), precision=3)))


if __name__ == "__main__":
    main()
