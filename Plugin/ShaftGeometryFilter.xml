<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- One name: class vtkShaftGeometryFilter, proxy ShaftGeometry, label "Shaft Geometry"
         (paraview.simple.ShaftGeometry). -->
    <SourceProxy name="ShaftGeometry"
                 class="vtkShaftGeometryFilter"
                 label="Shaft Geometry">
      <Documentation
        long_help="Shows the shaft between two patches and the candidate-list walk that used it."
        short_help="Shaft and candidate list between two patches.">
        Forms the shaft between an emitter and a receiver of the scene (Haines and
        Wallace 1991) exactly as the Radiosity filter does, and walks the same
        hierarchy to build the candidate list. Output "Shaft": the shaft as a closed
        convex polyhedron (cell data Part: 0 extent-box face, 1 plane of the plane
        set; PartIndex; field data PlaneCount, PlaneEquations). Output "Candidate
        Walk": the two reference boxes and every hierarchy item the walk classified
        (nodes as boxes, objects as triangles) with cell data Classification
        (0 outside, 1 overlapping, 2 inside, 3 reference), Depth and IsCandidate.
        Both carry field data CandidateCount, ItemsVisited and ShaftEmpty.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The scene: a polygon mesh whose polygons are the patches (the input of the
          Radiosity filter; radiometry arrays are not needed).
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="EmitterId"
                         command="SetEmitterId"
                         number_of_elements="1"
                         default_values="0">
        <Documentation>
          Input cell id of the emitter patch (used when Use Cell Lists is off).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ReceiverId"
                         command="SetReceiverId"
                         number_of_elements="1"
                         default_values="1">
        <Documentation>
          Input cell id of the receiver patch (used when Use Cell Lists is off).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseCellLists"
                         command="SetUseCellLists"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          When on, the emitter and the receiver are the cells listed in Emitter Cell
          Ids and Receiver Cell Ids: a whole object (a light of many quads, a block)
          becomes one reference item whose box bounds all its cells, and none of its
          cells can be a candidate.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ClusterLevel"
                         label="Cluster Level"
                         command="SetClusterLevel"
                         number_of_elements="1"
                         default_values="-1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="64" />
        <Documentation>
          A link of the hierarchical solve: at 0 or more, each item grows to the clusters
          of the hierarchical solve's tree at that depth that hold its cells (Shaft
          Radiosity's Cluster Level colours the same clusters), and the shaft is the one
          between the clusters' boxes. -1 (default): the items as given.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="EmitterCellIds"
                         command="AddEmitterCellId"
                         clean_command="ClearEmitterCellIds"
                         repeat_command="1"
                         number_of_elements_per_command="1"
                         use_index="0"
                         number_of_elements="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseCellLists"
                                   value="1"/>
        </Hints>
        <Documentation>
          Input cell ids of the emitter in cell-list mode.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ReceiverCellIds"
                         command="AddReceiverCellId"
                         clean_command="ClearReceiverCellIds"
                         repeat_command="1"
                         number_of_elements_per_command="1"
                         use_index="0"
                         number_of_elements="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="UseCellLists"
                                   value="1"/>
        </Hints>
        <Documentation>
          Input cell ids of the receiver in cell-list mode.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputVisitedItems"
                         command="SetOutputVisitedItems"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          When on, the Candidate Walk output holds every item the walk classified;
          when off, only the reference boxes and the candidates.
        </Documentation>
      </IntVectorProperty>

      <OutputPort name="Shaft" index="0"/>
      <OutputPort name="Candidate Walk" index="1"/>

      <Hints>
        <ShowInMenu category="Radiosity"/>
      </Hints>
    </SourceProxy>

    <!-- The filter's former label, "Radiosity Shaft", kept for the scripts that call
         paraview.simple.RadiosityShaft (Python states and traces name a filter by its
         label): the same class with every property of ShaftGeometry, and a deprecation
         warning when it is made. Saved .pvsm states name the proxy, ShaftGeometry, and
         need no alias. ParaView lists every plugin filter under Filters > Alphabetical,
         this one too: 5.11 has no hint that hides one. -->
    <SourceProxy name="RadiosityShaft"
                 class="vtkShaftGeometryFilter"
                 label="Radiosity Shaft"
                 base_proxygroup="filters"
                 base_proxyname="ShaftGeometry">
      <Deprecated deprecated_in="5.11 (ShaftRadiosity 0.1)"
                  to_remove_in="6.0 (ShaftRadiosity 1.0)">
        Radiosity Shaft is the former name of Shaft Geometry: use
        paraview.simple.ShaftGeometry, the same filter.
      </Deprecated>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
