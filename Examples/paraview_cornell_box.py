"""Light the Cornell box in ParaView (pvpython or pvbatch) and save a screenshot.

    ./run pvpython Examples/paraview_cornell_box.py [--output DIR] [--exposure X]

The pipeline is what a ParaView user builds from the menus: Sources > Radiosity >
Cornell Box, Filters > Radiosity > Shaft Radiosity, then a Calculator that scales the
point data Radiosity by the exposure and clamps it to [0, 1], shown with Map Scalars off
(the numbers are the colours) and lighting off (Ambient 1, Diffuse 0: radiosity already
is the light leaving the surface). Writes DIR/paraview_cornell.png (default out/).
"""
import argparse
import os

from paraview.simple import (Calculator, ColorBy, CornellBox, GetActiveViewOrCreate,
                             Render, SaveScreenshot, ShaftRadiosity, Show)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "out"))
    parser.add_argument("--exposure", type=float, default=4.0,
                        help="radiosity times this is the displayed value (clamped to 1)")
    parser.add_argument("--size", type=int, default=600)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    box = CornellBox()
    radiosity = ShaftRadiosity(Input=box)
    display = Calculator(Input=radiosity)
    display.AttributeType = "Point Data"
    display.ResultArrayName = "DisplayColor"
    x = args.exposure
    display.Function = ("iHat*min(%g*Radiosity_X,1)+jHat*min(%g*Radiosity_Y,1)"
                        "+kHat*min(%g*Radiosity_Z,1)" % (x, x, x))

    view = GetActiveViewOrCreate("RenderView")
    shown = Show(display, view)
    ColorBy(shown, ("POINTS", "DisplayColor"))
    shown.MapScalars = 0
    shown.Ambient = 1.0
    shown.Diffuse = 0.0
    view.OrientationAxesVisibility = 0
    view.ViewSize = [args.size, args.size]
    # The first render runs the pipeline and fits the camera to the data; the Cornell
    # box's own camera (looking in through the open front) is set after it.
    Render(view)
    view.CameraPosition = [278, 273, -800]
    view.CameraFocalPoint = [278, 273, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 39
    path = os.path.join(args.output, "paraview_cornell.png")
    SaveScreenshot(path, view, ImageResolution=[args.size, args.size])
    print("wrote", path)


if __name__ == "__main__":
    main()
