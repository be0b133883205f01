<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="OccupancyGrid"
                 class="vtkOccupancyGridFilter"
                 label="Occupancy Grid (OpenVDB)">
      <Documentation
        short_help="Voxelizes polygons into an OpenVDB occupancy grid."
        long_help="Marks the voxels a polygon surface occupies (OpenVDB meshToVolume), optionally writes them as a .vdb file and shows them as voxel cubes or points.">
        Voxelizes the polygons (and triangle strips) of the input with OpenVDB. A voxel
        is occupied when its centre lies within half a voxel diagonal of the surface
        (voxel size x sqrt(3)/2), or, with Fill Interior, inside the surface. Voxel
        (i, j, k) has its centre at world (i, j, k) x voxel size. The output shows the
        occupied voxels as the boundary of their cubes or as points, with field data
        VoxelSize, ActiveVoxelCount and, with a shaft, ShaftVoxelCount. With File Name
        set the grid is written as a standard .vdb (BoolGrid "occupancy", and "shaft"
        when restricted to a shaft) that pyopenvdb and vdb_print read. Bad input (no
        polygons, negative voxel size, too many voxels, unwritable file, shaft ids out of
        range) gives an error and an empty output, and writes no file.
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
          A polygonal surface. Only polygons and triangle strips are voxelized.
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="VoxelSize"
                            label="Voxel Size"
                            command="SetVoxelSize"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Edge length of a voxel in world units. 0 = automatic: Automatic Voxel
          Fraction times the diagonal of the polygons' bounding box.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AutomaticVoxelFraction"
                            label="Automatic Voxel Fraction"
                            command="SetAutomaticVoxelFraction"
                            number_of_elements="1"
                            default_values="0.01"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.000001" max="1" />
        <Documentation>
          Voxel size as a fraction of the bounding-box diagonal, used when Voxel Size
          is 0.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="FillInterior"
                         label="Fill Interior"
                         command="SetFillInterior"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also occupy every voxel whose centre lies inside the surface (OpenVDB's
          inside/outside classification by flood fill: every geometrically enclosed
          region is filled; a region open to the outside through a gap of 2 voxels or
          more gets only its shell, a gap below about 1.7 voxels is bridged). Off: the
          surface shell only.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputType"
                         label="Output Type"
                         command="SetOutputType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cubes" />
          <Entry value="1" text="Points" />
        </EnumerationDomain>
        <Documentation>
          Cubes: the boundary of the union of the voxel cubes, as quads (faces between
          two voxels are left out). Points: one vertex per voxel centre.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="FileName"
                            label="File Name"
                            command="SetFileName"
                            number_of_elements="1"
                            default_values="">
        <FileListDomain name="files" />
        <Hints>
          <FileChooser extensions="vdb" file_description="OpenVDB file" />
          <AcceptAnyFile />
        </Hints>
        <Documentation>
          The .vdb file to write (BoolGrid "occupancy", transform with the voxel size);
          empty = no file. Written through a temporary file renamed on success, so a
          failure never leaves a partial file.
        </Documentation>
      </StringVectorProperty>

      <IdTypeVectorProperty name="ShaftEmitterId"
                            label="Shaft Emitter Id"
                            command="SetShaftEmitterId"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          Input cell id of the shaft's emitter. With both shaft ids set (not -1) only
          the voxels inside the shaft between the two cells' bounding boxes are shown
          (and counted in ShaftVoxelCount). -1 = no shaft.
        </Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="ShaftReceiverId"
                            label="Shaft Receiver Id"
                            command="SetShaftReceiverId"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          Input cell id of the shaft's receiver (see Shaft Emitter Id). -1 = no shaft.
        </Documentation>
      </IdTypeVectorProperty>

      <IdTypeVectorProperty name="MaxVoxels"
                            label="Max Voxels"
                            command="SetMaxVoxels"
                            number_of_elements="1"
                            default_values="200000000"
                            panel_visibility="advanced">
        <Documentation>
          Refuse (error, empty output) when the estimated voxel count exceeds this:
          6 x surface area / voxel size^2, plus bounding-box volume / voxel size^3 with
          Fill Interior.
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="MemoryBudget"
                            label="Memory Budget (MiB)"
                            command="SetMemoryBudget"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e12" />
        <Documentation>
          Refuse (error, empty output) when the estimated voxels times 64 bytes exceed
          this many MiB; 0 = a quarter of physical memory.
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="Radiosity" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
