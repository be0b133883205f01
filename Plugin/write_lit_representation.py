"""Prints the composite representation ShaftRadiosityLitRepresentation of
ShaftRadiosityRepresentation.xml for the ParaView at hand: its GeometryRepresentation,
collapsed (base definitions merged in), renamed, with the SurfaceRepresentation subproxy
made ShaftRadiosityLitSurfaceRepresentation. Paste the output over that file's
PVRepresentationProxy element (after a ParaView upgrade).

    python3 Plugin/write_lit_representation.py [PVPYTHON]
"""
import subprocess
import sys

if "--raw" in sys.argv:
    # Inside pvpython: PrintXML writes to the C++ stdout, which the caller reads.
    from paraview.simple import GetActiveViewOrCreate  # noqa: F401  (starts a session)
    from paraview.modules.vtkRemotingServerManager import vtkSMProxyManager
    definitions = vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager() \
        .GetProxyDefinitionManager()
    definitions.GetCollapsedProxyDefinition(
        "representations", "GeometryRepresentation", None, True).PrintXML()
    sys.exit(0)

pvpython = sys.argv[1] if len(sys.argv) > 1 else "pvpython"
xml = subprocess.run([pvpython, __file__, "--raw"], check=True, capture_output=True,
                     text=True).stdout
start = xml.index("<PVRepresentationProxy")
xml = xml[start:xml.rindex("</PVRepresentationProxy>") + len("</PVRepresentationProxy>")]
xml = xml.replace('name="GeometryRepresentation"', 'name="ShaftRadiosityLitRepresentation"', 1)
old = 'proxygroup="representations" proxyname="SurfaceRepresentation"/>'
assert xml.count(old) == 1, "expected one SurfaceRepresentation subproxy"
xml = xml.replace(old, 'proxygroup="representations" proxyname="ShaftRadiosityLitSurfaceRepresentation"/>')
print("\n".join("    " + line for line in xml.splitlines()))
