"""Writes Examples/cornell_box.pvsm, the ParaView state of the lit Cornell box.

    ./run pvpython Examples/make_cornell_box_state.py [--output FILE]

The state holds what Examples/paraview_cornell_box.py builds: Sources > Radiosity >
Cornell Box, Filters > Radiosity > Shaft Radiosity, then a Calculator "Light" that
scales the point data Radiosity by an exposure of 4 and clamps it to [0, 1] (the walls'
radiosity is about 0.25, the light's about 17), shown with Map Scalars off (the numbers
are the colours) and ParaView's lighting off (Ambient 1, Diffuse 0: radiosity already is
the light leaving each surface), seen through the open front of the box. Open it with
File > Load State once the plugin is loaded (README: "Installing", "ParaView").
"""
import argparse
import os

import paraview.simple as simple

EXPOSURE = 4.0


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
    light = simple.Calculator(Input=radiosity)
    simple.RenameSource("Light", light)
    light.AttributeType = "Point Data"
    light.ResultArrayName = "Light"
    light.Function = "+".join("%s*min(%g*Radiosity_%s,1)" % (axis, EXPOSURE, c)
                              for axis, c in (("iHat", "X"), ("jHat", "Y"), ("kHat", "Z")))

    view = simple.GetActiveViewOrCreate("RenderView")
    shown = simple.Show(light, view)
    simple.ColorBy(shown, ("POINTS", "Light"))
    shown.MapScalars = 0
    shown.Ambient = 1.0
    shown.Diffuse = 0.0
    shown.SetScalarBarVisibility(view, False)
    view.OrientationAxesVisibility = 0
    # The first render runs the pipeline and fits the camera to the data (paraview.simple
    # does that once per view); the camera set after it is the one the state keeps.
    simple.Render(view)
    # The Cornell data's own camera: from z = -800 mm into the open front.
    view.CameraPosition = [278, 273, -800]
    view.CameraFocalPoint = [278, 273, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 39
    simple.SetActiveSource(radiosity)  # the filter's properties open in the GUI
    simple.SaveState(args.output)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
