<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="CornellBox"
                 class="vtkCornellBoxSource"
                 label="Cornell Box">
      <Documentation
        short_help="The Cornell box (or the cluttered benchmark room) as polygons."
        long_help="The engine's built-in scenes with Emission and Reflectance cell data.">
        Produces the Cornell box (Cornell Program of Computer Graphics data, in
        millimetres, with its two blocks) or the cluttered room of the benchmark, as
        quads with RGB cell arrays Emission and Reflectance, ready for Shaft Radiosity.
      </Documentation>

      <IntVectorProperty name="Scene"
                         label="Scene"
                         command="SetScene"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cornell Box" />
          <Entry value="1" text="Cluttered Room" />
        </EnumerationDomain>
        <Documentation>
          Cornell Box (default) or Cluttered Room (a closed room with a ceiling light
          and Boxes small boxes at pseudo-random positions).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Subdivisions"
                         label="Subdivisions"
                         command="SetSubdivisions"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Every wall is meshed into about Subdivisions x Subdivisions quads.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Boxes"
                         label="Boxes"
                         command="SetBoxes"
                         number_of_elements="1"
                         default_values="200">
        <IntRangeDomain name="range" min="0" max="5000" />
        <Documentation>
          Number of small boxes in the cluttered room.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Seed"
                         label="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the cluttered room's pseudo-random box positions.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OpenSide"
                         label="Open Side"
                         command="SetOpenSide"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="-Z (published coordinates)" />
          <Entry value="1" text="+Z (toward the default camera)" />
        </EnumerationDomain>
        <Documentation>
          Which way the Cornell box's open side faces. +Z (default here; the VTK class
          defaults to -Z): the box turned half a turn about its vertical axis, so that
          ParaView's default camera, which looks along -Z, looks in through the open
          side with the red wall on the left. -Z: the published coordinates (a camera at
          z = -800 looking along +Z). The cluttered room is closed and never turned.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Radiosity" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
