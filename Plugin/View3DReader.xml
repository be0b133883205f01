<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="View3DReader"
                 class="vtkView3DReader"
                 label="View3D Reader">
      <Documentation
        short_help="Reads a View3D input file (.vs3) as polygons with their emissivities."
        long_help="The surfaces of a View3D input file, with their numbers, names, emissivities and obstruction flags.">
        Reads the 3-D input file of View3D (the NIST view-factor program), in its vertex
        format (F 3) or BLAST's surface format (F 3a): its vertices and surfaces become
        points and polygons (a triangle or a quad per surface, in View3D's vertex order),
        with cell arrays Emissivity, SurfaceId, SurfaceName,
        Obstruction (1 for obstruction-only surfaces), Base and Combine, and field data
        Title, ConvergenceEps, Enclosure and ControlValues. A bad file is an error naming
        its line, and gives an empty output.
      </Documentation>

      <StringVectorProperty name="FileName"
                            animateable="0"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>
          The View3D input file to read.
        </Documentation>
      </StringVectorProperty>

      <Hints>
        <ReaderFactory extensions="vs3"
                       file_description="View3D input files" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
