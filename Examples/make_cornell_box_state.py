"""Writes Examples/cornell_box.pvsm, the ParaView state of the lit Cornell box.

    ./run pvpython Examples/make_cornell_box_state.py [--output FILE]

The state holds what a user builds from the menus: Sources > Radiosity > Cornell Box
(Open Side +Z, ParaView's default), Filters > Radiosity > Shaft Radiosity, shown by the
plugin's lit representation (RadiosityColor with the automatic exposure, Ambient 1,
Diffuse 0, Map Scalars off), and the Cornell data's own camera turned with the box:
looking in through the open side, the red wall on the left. Open it with
File > Load State once the plugin is loaded (README: "Installing").
"""
import argparse
import os

import paraview.simple as simple

# The published camera (z = -800 mm, looking along +z at the box's centre) turned half
# a turn about the box's vertical axis (x = 278, z = 279.6), as Open Side +Z turns the box.
CAMERA_POSITION = [278, 273, 2 * 279.6 + 800]
CAMERA_FOCAL_POINT = [278, 273, 2 * 279.6]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default=os.path.join(here, "cornell_box.pvsm"))
    args = parser.parse_args()
    for name in ("CornellBox", "ShaftRadiosity"):
        if not hasattr(simple, name):
            raise SystemExit("the ShaftRadiosity plugin is not loaded (PV_PLUGIN_PATH)")

    box = simple.CornellBox()
    simple.RenameSource("Cornell Box", box)
    radiosity = simple.ShaftRadiosity(Input=box)
    simple.RenameSource("Shaft Radiosity", radiosity)

    view = simple.GetActiveViewOrCreate("RenderView")
    simple.Show(radiosity, view)
    view.OrientationAxesVisibility = 0
    # The first render runs the pipeline and fits the camera to the data (paraview.simple
    # does that once per session); the camera set after it is the one the state keeps.
    simple.Render(view)
    view.CameraPosition = CAMERA_POSITION
    view.CameraFocalPoint = CAMERA_FOCAL_POINT
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 39
    simple.SaveState(args.output)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
