<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShaftRadiosity"
                 class="vtkShaftRadiosityFilter"
                 label="Shaft Radiosity">
      <Documentation
        short_help="Radiosity lighting with shaft-culled ray-cast visibility."
        long_help="Solves the radiosity equation on the polygons of a polygonal mesh.">
        Lights the polygons of the input (one patch per polygon) by radiosity. Visibility
        between patches is found with shadow rays; with Visibility Mode Shaft each
        emitter-receiver pair gets a shaft (Haines and Wallace 1991) whose candidate list
        is the only geometry its rays test. Input cell data: Emission (1 or 3
        components, at least 0) and Reflectance (1 or 3 components, in [0, 1)). Output 0
        is the mesh with cell data Radiosity and Irradiance, point data Radiosity and
        field data counting rays, shafts and iterations; output 1 is the convergence
        history as a table.
      </Documentation>

      <OutputPort name="Lit Mesh" index="0" />
      <OutputPort name="Convergence" index="1" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="cell_arrays"
                          attribute_type="cell"
                          number_of_components="1,3"
                          optional="1" />
        <Documentation>
          A polygonal mesh with cell arrays for emission and reflectance.
        </Documentation>
      </InputProperty>

      <StringVectorProperty name="Emission"
                            label="Emission"
                            command="SetEmissionArrayName"
                            number_of_elements="1"
                            default_values="Emission"
                            panel_visibility="default">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Cell array with the emitted radiosity of each polygon (input array 0; 1 or 3
          components, at least 0, somewhere more than 0).
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="Reflectance"
                            label="Reflectance"
                            command="SetReflectanceArrayName"
                            number_of_elements="1"
                            default_values="Reflectance"
                            panel_visibility="default">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Cell array with the diffuse reflectance of each polygon (input array 1; 1 or 3
          components in [0, 1)). Without one, Default Reflectance is used.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Mode"
                         label="Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="Radiometric" />
          <Entry value="2" text="Thermal" />
          <Entry value="3" text="View Factors" />
        </EnumerationDomain>
        <Documentation>
          What the input's cell arrays mean. Radiometric: Emission and Reflectance, in any
          units. Thermal: Temperature (K) and Emissivity; each patch emits eps sigma T^4
          and reflects 1 - eps, Radiosity and Irradiance are in W/m^2, and the output
          gains NetHeatFlux (W/m^2 leaving each patch), SkyViewFactor and the power
          balance (TotalEmittedPower, NetHeatFlow, ClosurePower, ResidualPower, W).
          View Factors: no radiometry needed; every patch emits 1 and reflects nothing,
          so Irradiance is its row sum, for a Form Factor File of a geometry-only model.
          Automatic (default): Thermal where the input has Temperature and Emissivity
          and no Emission, View Factors where it has none of them and a Form Factor File
          is set, else Radiometric.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Temperature"
                            label="Temperature"
                            command="SetTemperatureArrayName"
                            number_of_elements="1"
                            default_values="Temperature"
                            panel_visibility="default">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Thermal mode: cell array with each polygon's temperature in K (input array 2;
          1 component, finite, at least 0).
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="Emissivity"
                            label="Emissivity"
                            command="SetEmissivityArrayName"
                            number_of_elements="1"
                            default_values="Emissivity"
                            panel_visibility="default">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Thermal mode: cell array with each polygon's gray, diffuse emissivity (input
          array 3; 1 component in (0, 1]).
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="ClusterLevel"
                         label="Cluster Level"
                         command="SetClusterLevel"
                         number_of_elements="1"
                         default_values="-1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="64" />
        <Documentation>
          At 0 or more, cell data Cluster: each patch's cluster of the hierarchical
          solve's tree at that depth (0: the root), to colour by and see the hierarchy.
          -1 (default): none.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="LengthScale"
                            label="Length Scale"
                            command="SetLengthScale"
                            number_of_elements="1"
                            default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-300" />
        <Documentation>
          Thermal mode: metres per mesh unit, for the powers in field data (W).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SkyTemperature"
                            label="Sky Temperature"
                            command="SetSkyTemperature"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>
          Thermal mode: the temperature (K) of what a patch sees past every other patch
          (an open scene's sky), received over its SkyViewFactor. 0 (default): a cold,
          black sky. Above 0 it needs the Gathering solver.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="VisibilityMode"
                         label="Visibility Mode"
                         command="SetVisibilityMode"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="All Objects" />
          <Entry value="2" text="Hierarchy" />
          <Entry value="3" text="Shaft" />
          <Entry value="4" text="Embree" />
        </EnumerationDomain>
        <Documentation>
          How visibility between patches is found. None: no occlusion (every pair fully
          visible). All Objects: every shadow ray tests every triangle (the naive
          reference). Hierarchy: every shadow ray traverses the bounding-volume
          hierarchy from its root (the paper's baseline). Shaft (default): shaft culling
          with candidate lists and a shadow cache. Embree: the shadow rays are answered by
          Intel Embree 3 (float32, packets of 16), for comparison; only where the plugin
          was built with Embree, an error otherwise.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="EmitterSamples"
                         label="Emitter Samples"
                         command="SetEmitterSamples"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="1024" />
        <Documentation>
          Shadow-ray targets per emitter patch.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ReceiverSamples"
                         label="Receiver Samples"
                         command="SetReceiverSamples"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="1" text="1" />
          <Entry value="3" text="3" />
          <Entry value="6" text="6" />
          <Entry value="7" text="7" />
        </EnumerationDomain>
        <Documentation>
          Quadrature points per receiver triangle: 1, 3, 6 or 7 (Dunavant rules, exact to degree 1, 2, 4 and 5).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Solver"
                         label="Solver"
                         command="SetSolver"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Progressive Refinement" />
          <Entry value="1" text="Gathering" />
          <Entry value="2" text="Automatic" />
          <Entry value="3" text="Hierarchical" />
        </EnumerationDomain>
        <Documentation>
          Automatic (default): Gathering where its stored matrix fits the memory budget,
          else Progressive Refinement. Progressive Refinement shoots the patch with the
          most unshot power first; Gathering computes every pair once into a symmetric
          matrix and solves it by conjugate gradients (fast at reflectance near 1), and
          carries the form-factor errors through to RadiosityError exactly.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VisibilityEstimator"
                         label="Visibility Estimator"
                         command="SetVisibilityEstimator"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Sampled" />
        </EnumerationDomain>
        <Documentation>
          Exact (default): the shaft's candidates are cut out of the emitter as seen from
          each receiver point, and unblocked pairs use the double contour integral; the
          factors converge to the true ones. Sampled: Emitter Samples shadow rays per
          point, each visible emitter cell weighted by its own exact factor.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TargetError"
                            label="Target Error"
                            command="SetTargetError"
                            number_of_elements="1"
                            default_values="1e-3">
        <DoubleRangeDomain name="range" min="1e-9" max="0.5" />
        <Documentation>
          Relative radiosity error aimed at: blocked pairs are integrated adaptively until
          their estimated error is below this times (1 - max reflectance). The error
          reached is reported as ErrorEstimate and the RadiosityError cell array.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxSubdivision"
                         label="Max Subdivision"
                         command="SetMaxSubdivision"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="12" />
        <Documentation>
          Depth limit of each pair's adaptive subdivision (4^depth triangles per receiver
          triangle); 0 lets the engine choose from Target Error and the reflectance.
          Pairs that stop at the limit above their error target are counted in the field
          data PairsAtDepthLimit and PairsShortOfTarget.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ClosureCorrection"
                         label="Closure Correction"
                         command="SetClosureCorrection"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          For closed scenes only: scale the stored form factors (symmetrically, keeping
          reciprocity) until every row sums to 1. What it moves is added to
          RadiosityError. Off by default; ignored by progressive refinement.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ConvergenceTolerance"
                            label="Convergence Tolerance"
                            command="SetConvergenceTolerance"
                            number_of_elements="1"
                            default_values="1e-4">
        <DoubleRangeDomain name="range" min="1e-12" max="0.5" />
        <Documentation>
          The solve stops when unshot power / total power falls below this.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="MaxIterations"
                         label="Max Iterations"
                         command="SetMaxIterations"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Most shots (progressive refinement) or sweeps (gathering); 0 = automatic.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FormFactorKernel"
                         label="Form Factor Kernel"
                         command="SetFormFactorKernel"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Point To Polygon" />
          <Entry value="1" text="Disk" />
        </EnumerationDomain>
        <Documentation>
          Point To Polygon (default): the exact differential-area-to-polygon form factor
          of the visible part of the emitter. Disk: the disk approximation of Wallace et al.
          1989 per emitter sample.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="DefaultReflectance"
                            label="Default Reflectance"
                            command="SetDefaultReflectance"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="0.999" />
        <Documentation>
          Reflectance of every patch when the input has no reflectance array.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Exposure"
                            label="Exposure"
                            command="SetExposure"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e12" />
        <Documentation>
          Brightness of the RadiosityColor array, the colours shown on Apply: the
          radiosity times Exposure, clamped to white, gamma 2.2. 0 (default) = automatic:
          the brightest non-emitting patch is white; the exposure used is the field data
          Exposure.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Threads for vtkSMPTools (STDThread backend); 0 = all cores.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MemoryBudget"
                            label="Memory Budget (MiB)"
                            command="SetMemoryBudget"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1e12" />
        <Documentation>
          Memory the solve may use, in MiB; 0 = a quarter of physical memory. The
          gathering solver's matrix and the row cache get what the per-patch state
          leaves (Automatic then solves progressively); a scene that does not fit at
          all is refused with an error.
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="FormFactorInputFileName"
                            label="Form Factor Input File Name"
                            command="SetFormFactorInputFileName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <FileListDomain name="files" />
        <Hints>
          <FileChooser extensions="mtx" file_description="View factors this filter wrote (Matrix Market .mtx)" />
        </Hints>
        <Documentation>
          A view-factor file this filter wrote (.mtx) to solve from instead of
          integrating every pair: its patches must be this mesh's (cell ids and areas).
          Solved by the Gathering solver; its factors' own errors are unknown, which a
          warning says. Empty (default): none.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="FormFactorFileName"
                            label="Form Factor File Name"
                            command="SetFormFactorFileName"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <FileListDomain name="files" />
        <Hints>
          <FileChooser extensions="mtx txt vf" file_description="View factors (Matrix Market .mtx or View3D text)" />
          <AcceptAnyFile />
        </Hints>
        <Documentation>
          Writes the view-factor matrix among patches F(i -> j), with each patch's area
          and emissivity (1 - reflectance), for thermal tools; empty = no export. ".mtx":
          sparse Matrix Market (patch cell ids in its comment header); anything else:
          View3D's text output format. Written through a temporary file renamed on
          success, so a failure never leaves a partial file.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="FormFactorFormat"
                         label="Form Factor Format"
                         command="SetFormFactorFormat"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic" />
          <Entry value="1" text="View3D" />
          <Entry value="2" text="MatrixMarket" />
        </EnumerationDomain>
        <Documentation>
          Format of the form-factor file: Automatic (".mtx": Matrix Market, any other
          name: View3D text), View3D (View3D's text output, format 0) or MatrixMarket
          (sparse coordinate real general).
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="Radiosity" />
        <View type="SpreadSheetView" port="1" />
        <!-- The lit mesh shows its RadiosityColor as light (ShaftRadiosityRepresentation.xml). -->
        <Representation view="RenderView" type="ShaftRadiosityLitRepresentation" port="0" />
        <RepresentationType view="RenderView" type="Surface" port="0" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
