"""Runs inside the paraview GUI (paraview --script): what a user does from the menus,
Sources > Radiosity > Cornell Box, Filters > Radiosity > Shaft Radiosity, Apply, as the
same server-manager calls (Show goes through the controller the Apply button uses, so
the filter's representation hints apply as they do there). Nothing is set on the
display or the camera. Writes the marker SHAFTRADIOSITY_GUI_MARKER when done; the driver
(GuiScreenshot.py) then photographs the window."""
import os

import traceback

from paraview.simple import (CornellBox, GetActiveViewOrCreate, GetDisplayProperties, Render,
                             ShaftRadiosity, Show)


def first_apply():
    box = CornellBox(Subdivisions=3)
    lit = ShaftRadiosity(Input=box)
    lit.ReceiverSamples = 1  # a quicker solve; the display path is what is tested
    view = GetActiveViewOrCreate("RenderView")
    Show(box, view)  # the source is shown first, as on its own Apply ...
    Render(view)
    Show(lit, view)  # ... then the filter's Apply shows the lit mesh
    Render(view)
    display = GetDisplayProperties(lit, view)
    return "representation %s Ambient %g Diffuse %g MapScalars %d ColorArrayName %s" % (
        display.GetXMLName(), display.Ambient, display.Diffuse, display.MapScalars,
        display.ColorArrayName[1])


try:
    result = first_apply()
except Exception:  # the GUI would swallow it: hand it to the driver
    result = "FAIL: " + traceback.format_exc()
with open(os.environ["SHAFTRADIOSITY_GUI_MARKER"], "w") as f:
    f.write(result + "\n")
