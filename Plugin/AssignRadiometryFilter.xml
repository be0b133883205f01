<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AssignRadiometry"
                 class="vtkAssignRadiometryFilter"
                 label="Assign Radiometry">
      <Documentation
        short_help="Emission and Reflectance cell arrays from a table keyed by group id or cell id."
        long_help="Gives a mesh read from a file the light and materials Shaft Radiosity needs.">
        Adds the RGB cell arrays Emission and Reflectance that Shaft Radiosity reads.
        Each row of the table (CSV: key, name, emission, reflectance) says what the
        cells with one key emit and reflect. The key of a cell is its value in Key Array
        (for an OBJ file, GroupIds: 0 for the first "g" group of the file, in order) or,
        with Key Array empty, its cell id (rows then give ranges such as 0-99). A key may
        be "*" for every other cell. Emission: 1 or 3 numbers at least 0; reflectance:
        1 or 3 numbers in [0, 1), space-separated. A malformed table, a key no row names,
        or a row whose key no cell has gives an error and an empty output.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          A polygonal mesh, for example from an OBJ, STL, PLY or VTK file.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="KeyArrayName"
                            label="Key Array"
                            command="SetKeyArrayName"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Name of the cell array whose values are the table's keys (GroupIds for OBJ
          files, or any whole-numbered id array). Empty: the cell ids are the keys.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="TableFileName"
                            label="Table File"
                            command="SetTableFileName"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files" />
        <Documentation>
          A CSV file with the table. When set, it is used instead of Table.
        </Documentation>
        <Hints>
          <FileChooser extensions="csv txt" file_description="Radiometry table" />
        </Hints>
      </StringVectorProperty>

      <StringVectorProperty name="Table"
                            label="Table"
                            command="SetTable"
                            number_of_elements="1"
                            default_values="*, everything, 0, 0.5">
        <Documentation>
          The table as text, one row per line: key, name, emission, reflectance.
        </Documentation>
        <Hints>
          <Widget type="multi_line" />
        </Hints>
      </StringVectorProperty>

      <Hints>
        <ShowInMenu category="Radiosity" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
