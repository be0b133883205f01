"""Light the Cornell box in ParaView (pvpython or pvbatch) and save a screenshot.

    ./run pvpython Examples/paraview_cornell_box.py [--output DIR] [--exposure X]

The pipeline is what a ParaView user builds from the menus: Sources > Radiosity >
Cornell Box, Filters > Radiosity > Shaft Radiosity, Apply. Nothing else is needed: the
filter's RadiosityColor array (the radiosity tone-mapped to RGB) is shown as it is, not
lit again by ParaView's lights (the plugin's ShaftRadiosityLitRepresentation), and
ParaView's Cornell Box faces its open side toward the default camera. Writes
DIR/paraview_cornell.png (default out/).
"""
import argparse
import os

from paraview.simple import (CornellBox, GetActiveViewOrCreate, Render, SaveScreenshot,
                             ShaftRadiosity, Show)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "out"))
    parser.add_argument("--exposure", type=float, default=0.0,
                        help="radiosity times this is white; 0 = automatic")
    parser.add_argument("--size", type=int, default=600)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    Show(ShaftRadiosity(Input=CornellBox(), Exposure=args.exposure), view)
    Render(view)  # the first render fits the default camera (looking along -z) to the box
    path = os.path.join(args.output, "paraview_cornell.png")
    SaveScreenshot(path, view, ImageResolution=[args.size, args.size])
    print("wrote", path)


if __name__ == "__main__":
    main()
