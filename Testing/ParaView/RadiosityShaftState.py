# A Python state as ParaView writes it for Cornell Box -> the shaft filter under its
# former label, "Radiosity Shaft" (paraview.simple.RadiosityShaft):
# TestShaftGeometryParaView runs it.

# state file generated using paraview version 5.11.0
import paraview
paraview.compatibility.major = 5
paraview.compatibility.minor = 11

#### import the simple module from the paraview
from paraview.simple import *
#### disable automatic camera reset on 'Show'
paraview.simple._DisableFirstRenderCameraReset()

# ----------------------------------------------------------------
# setup the data processing pipelines
# ----------------------------------------------------------------

# create a new 'Cornell Box'
cornellBox1 = CornellBox(registrationName='CornellBox1')

# create a new 'Radiosity Shaft'
radiosityShaft1 = RadiosityShaft(registrationName='RadiosityShaft1', Input=cornellBox1)
radiosityShaft1.EmitterId = 324
radiosityShaft1.ReceiverId = 21

# ----------------------------------------------------------------
# restore active source
SetActiveSource(radiosityShaft1)
# ----------------------------------------------------------------
