<ServerManagerConfiguration>
  <!-- How Shaft Radiosity's lit mesh is shown on a first Apply in a render view (the
       filter's XML names ShaftRadiosityLitRepresentation in a Representation hint):
       ParaView 5.11's own GeometryRepresentation with three defaults changed, so that
       the RadiosityColor array (the filter makes it the active point scalars, which
       ParaView colours by) appears as the light it is. The radiosity already is the
       light leaving each surface, so ParaView's lights must not shade it a second time
       (Ambient 1, Diffuse 0), and its bytes are colours, not values for a colour map
       (Map Scalars off). Every setting can still be changed in the Properties panel.
       ParaView XML has no hint for representation property defaults. The surface
       representation is derived from ParaView's (base_proxyname, override="1"). The
       composite one below is ParaView 5.11's GeometryRepresentation written out whole
       (as vtkSMProxyDefinitionManager::GetCollapsedProxyDefinition gives it) with the
       one SurfaceRepresentation subproxy line changed: deriving it too would keep the
       base's subproxy of that name beside ours, and ParaView then warns on every Show
       that it replaces one by the other. Regenerate it for another ParaView version
       with Plugin/write_lit_representation.py. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="ShaftRadiosityLitSurfaceRepresentation"
                         class="vtkGeometryRepresentationWithFaces"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1"
                            default_values="1" override="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1"
                            default_values="0" override="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
      </DoubleVectorProperty>
      <IntVectorProperty name="MapScalars" command="SetMapScalars" number_of_elements="1"
                         default_values="0" override="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </RepresentationProxy>

    <PVRepresentationProxy name="ShaftRadiosityLitRepresentation" class="vtkPVCompositeRepresentation" processes="client|renderserver|dataserver">
      <InputProperty command="SetSelectionConnection" name="Selection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkSelection"/>
        </DataTypeDomain>
        <Documentation>Set the selection.</Documentation>
      </InputProperty>
      <IntVectorProperty command="SetVisibility" default_values="1" name="Visibility" number_of_elements="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Set the visibility for this&#xa;        representation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetForceUseCache" default_values="0" is_internal="1" name="ForceUseCache" number_of_elements="1">
        <BooleanDomain name="bool"/>
        <Documentation>Typically UseCache and CacheKey are updated by the View&#xa;        and representations cache based on what the view tells it. However in&#xa;        some cases we may want to force a representation to cache irrespective&#xa;        of the view (e.g. comparative views). In which case these ivars can up&#xa;        set. If ForcedCacheKey is true, it overrides UseCache and CacheKey.&#xa;        Instead, ForcedCacheKey is used.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetForcedCacheKey" default_values="none" is_internal="1" name="ForcedCacheKey" number_of_elements="1">
        <DoubleRangeDomain name="range"/>
        <Documentation>Typically UseCache and CacheKey are updated by the View&#xa;        and representations cache based on what the view tells it. However in&#xa;        some cases we may want to force a representation to cache irrespective&#xa;        of the view (e.g. comparative views). In which case these ivars can up&#xa;        set. If ForcedCacheKey is true, it overrides UseCache and CacheKey.&#xa;        Instead, ForcedCacheKey is used.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSelectionVisibility" default_values="1" name="SelectionVisibility" number_of_elements="1" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Set the visibility for the selection, if&#xa;        any.</Documentation>
      </IntVectorProperty>
      <RepresentationType subproxy="OutlineRepresentation" text="Outline"/>
      <RepresentationType subproxy="FeatureEdgesRepresentation" text="Feature Edges"/>
      <RepresentationType subproxy="SurfaceRepresentation" subtype="Points" text="Points"/>
      <RepresentationType subproxy="SurfaceRepresentation" subtype="Wireframe" text="Wireframe"/>
      <RepresentationType subproxy="SurfaceRepresentation" subtype="Surface" text="Surface"/>
      <RepresentationType subproxy="SurfaceRepresentation" subtype="Surface With Edges" text="Surface With Edges"/>
      <RepresentationType subproxy="Glyph3DRepresentation" subtype="Surface" text="3D Glyphs"/>
      <RepresentationType subproxy="PointGaussianRepresentation" text="Point Gaussian"/>
      <StringVectorProperty command="GetRepresentationTypes" information_only="1" name="RepresentationTypesInfo" si_class="vtkSIDataArrayProperty">
        <Documentation>Property that lists the available representation types.&#xa;        This is used by the domain for &#x22;Representation&#x22; to setup the list of&#xa;        types available correctly.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty command="SetActiveRepresentation" default_values="Surface" name="Representation" number_of_elements="1" panel_visibility="default" panel_widget="display_representation_selector">
        <Documentation>Choose the type for the representation.</Documentation>
        <RepresentationTypeDomain name="list">
          <RequiredProperties>
            <Property function="StringList" name="RepresentationTypesInfo"/>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </RepresentationTypeDomain>
      </StringVectorProperty>
      <StringVectorProperty command="SetCellFieldDataArrayName" default_values="vtkOriginalCellIds" name="SelectionCellFieldDataArrayName" number_of_elements="1" panel_visibility="never">
        <ArrayListDomain input_domain_name="input_array_cell" name="array_list">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <StringVectorProperty command="SetPointFieldDataArrayName" default_values="vtkOriginalPointIds" name="SelectionPointFieldDataArrayName" number_of_elements="1" panel_visibility="never">
        <ArrayListDomain input_domain_name="input_array_point" name="array_list">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <SubProxy>
        <Proxy name="SurfaceRepresentation" proxygroup="representations" proxyname="ShaftRadiosityLitSurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup panel_visibility="default" panel_widget="ColorEditor" label="Coloring">
            <Property name="AmbientColor"/>
            <Property name="ColorArrayName"/>
            <Property name="DiffuseColor"/>
            <Property name="LookupTable"/>
            <Property name="UseSeparateColorMap"/>
          </PropertyGroup>
          <PropertyGroup label="Scalar Coloring">
            <Property name="MapScalars" panel_visibility="advanced"/>
            <Property name="MultiComponentsMapping" panel_visibility="advanced"/>
            <Property name="InterpolateScalarsBeforeMapping" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Styling">
            <Property name="Opacity" panel_visibility="default"/>
            <Property name="PointSize" panel_visibility="advanced" panel_visibility_default_for_representation="points"/>
            <Property name="LineWidth" panel_visibility="advanced" panel_visibility_default_for_representation="wireframe"/>
            <Property name="RenderLinesAsTubes" panel_visibility="advanced" panel_visibility_default_for_representation="wireframe"/>
            <Property name="RenderPointsAsSpheres" panel_visibility="advanced" panel_visibility_default_for_representation="points"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Volume" inverse="1"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Lighting">
            <Property name="Interpolation" panel_visibility="advanced"/>
            <Property name="Specular" panel_visibility="default"/>
            <Property name="SpecularColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="InteractiveSelectionColor" panel_visibility="never"/>
            <Property name="SpecularPower" panel_visibility="advanced"/>
            <Property name="Luminosity" panel_visibility="advanced"/>
            <Property name="Ambient" panel_visibility="advanced"/>
            <Property name="Diffuse" panel_visibility="advanced"/>
            <Property name="Roughness" panel_visibility="advanced"/>
            <Property name="Metallic" panel_visibility="advanced"/>
            <Property name="EdgeTint" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="Anisotropy" panel_visibility="advanced"/>
            <Property name="AnisotropyRotation" panel_visibility="advanced"/>
            <Property name="BaseIOR" panel_visibility="advanced"/>
            <Property name="CoatStrength" panel_visibility="advanced"/>
            <Property name="CoatIOR" panel_visibility="advanced"/>
            <Property name="CoatRoughness" panel_visibility="advanced"/>
            <Property name="CoatColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="SelectTCoordArray" panel_visibility="advanced"/>
            <Property name="SelectNormalArray" panel_visibility="advanced"/>
            <Property name="SelectTangentArray" panel_visibility="advanced"/>
            <Property name="Texture" panel_visibility="advanced"/>
            <Property name="RepeatTextures" panel_visibility="advanced"/>
            <Property name="InterpolateTextures" panel_visibility="advanced"/>
            <Property name="SeamlessU" panel_visibility="advanced"/>
            <Property name="SeamlessV" panel_visibility="advanced"/>
            <Property name="UseMipmapTextures" panel_visibility="advanced"/>
            <Property name="ShowTexturesOnBackface" panel_visibility="advanced"/>
            <Property name="BaseColorTexture" panel_visibility="advanced"/>
            <Property name="NormalTexture" panel_visibility="advanced"/>
            <Property name="NormalScale" panel_visibility="advanced"/>
            <Property name="CoatNormalTexture" panel_visibility="advanced"/>
            <Property name="CoatNormalScale" panel_visibility="advanced"/>
            <Property name="MaterialTexture" panel_visibility="advanced"/>
            <Property name="OcclusionStrength" panel_visibility="advanced"/>
            <Property name="AnisotropyTexture" panel_visibility="advanced"/>
            <Property name="EmissiveTexture" panel_visibility="advanced"/>
            <Property name="EmissiveFactor" panel_visibility="advanced"/>
            <Property name="FlipTextures" panel_visibility="advanced"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Volume" inverse="1"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Edge Styling">
            <Property name="EdgeColor" panel_widget="color_selector_with_palette" panel_visibility="advanced" panel_visibility_default_for_representation="Surface With Edges"/>
          </PropertyGroup>
          <PropertyGroup label="Backface Styling">
            <Property name="BackfaceRepresentation" panel_visibility="advanced"/>
            <Property name="BackfaceAmbientColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="BackfaceDiffuseColor" panel_widget="color_selector" panel_visibility="advanced"/>
            <Property name="BackfaceOpacity" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Transforming">
            <Property name="Position" panel_visibility="advanced"/>
            <Property name="Scale" panel_visibility="advanced"/>
            <Property name="Orientation" panel_visibility="advanced"/>
            <Property name="Origin" panel_visibility="advanced"/>
            <Property name="CoordinateShiftScaleMethod" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup label="Miscellaneous">
            <Property name="Pickable" panel_visibility="advanced"/>
            <Property name="StaticMode" panel_visibility="never"/>
            <Property name="SuppressLOD" panel_visibility="never"/>
            <Property name="UserTransform" panel_visibility="never"/>
            <Property name="Triangulate" panel_visibility="advanced"/>
            <Property name="UseShaderReplacements" panel_visibility="advanced"/>
            <Property name="ShaderReplacements" panel_visibility="advanced"/>
            <Property name="NonlinearSubdivisionLevel" panel_visibility="advanced"/>
            <Property name="BlockColorsDistinctValues" panel_visibility="advanced"/>
            <Property name="UseDataPartitions" panel_visibility="advanced"/>
          </PropertyGroup>
          <PropertyGroup panel_visibility="advanced" label="Ray Tracing">
            <Property name="OSPRayUseScaleArray"/>
            <Property name="OSPRayScaleArray"/>
            <Property name="OSPRayScaleFunction"/>
            <Property name="OSPRayMaterial"/>
          </PropertyGroup>
          <PropertyGroup label="Blocks" panel_widget="DataAssemblyEditor" panel_visibility="multiblock_inspector">
            <Property name="BlockSelectors" function="Selectors"/>
            <Property name="BlockColors" function="Colors"/>
            <Property name="BlockOpacities" function="Opacities"/>
            <Hints>
              <DataAssemblyPropertyWidget use_inputname_as_header="1" link_active_selection="1"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="OutlineRepresentation" proxygroup="representations" proxyname="OutlineRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="FeatureEdgesRepresentation" proxygroup="representations" proxyname="FeatureEdgesRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Glyph3DRepresentation" proxygroup="representations" proxyname="Glyph3DRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Glyph Parameters" panel_visibility="advanced">
            <Property name="Masking" panel_visibility="never"/>
            <Property name="MeshVisibility" panel_visibility="never"/>
            <Property name="Orient" panel_visibility="advanced"/>
            <Property name="OrientationMode" panel_visibility="advanced"/>
            <Property name="SelectOrientationVectors" panel_visibility="advanced"/>
            <Property name="Scaling" panel_visibility="advanced"/>
            <Property name="ScaleMode" panel_visibility="advanced"/>
            <Property name="ScaleFactor" panel_visibility="advanced"/>
            <Property name="SelectMaskArray" panel_visibility="never"/>
            <Property name="SelectScaleArray" panel_visibility="advanced"/>
            <Property name="GlyphType" panel_visibility="advanced" panel_visibility_default_for_representation="3d glyphs"/>
            <Property name="UseGlyphTable" panel_visibility="advanced"/>
            <Property name="GlyphTableIndexArray" panel_visibility="advanced"/>
            <Property name="UseCompositeGlyphTable" panel_visibility="advanced"/>
            <Property name="UseGlyphCullingAndLOD" panel_visibility="advanced"/>
            <Property name="LODValues" panel_visibility="advanced"/>
            <Property name="ColorByLODIndex" panel_visibility="advanced"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="3D Glyphs"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="PointGaussianRepresentation" proxygroup="representations" proxyname="PointGaussianRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Point Gaussian">
            <Property name="GaussianRadius"/>
            <Property name="ShaderPreset"/>
            <Property name="CustomTriangleScale"/>
            <Property name="CustomShader"/>
            <Property name="Emissive"/>
            <Property name="ScaleByArray"/>
            <Property name="SetScaleArray"/>
            <Property name="ScaleArrayComponent"/>
            <Property name="UseScaleFunction"/>
            <Property name="ScaleTransferFunction"/>
            <Property name="OpacityByArray"/>
            <Property name="OpacityArray"/>
            <Property name="OpacityArrayComponent"/>
            <Property name="OpacityTransferFunction"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Point Gaussian"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
      <ProxyProperty name="DataAxesGrid" command="SetGridAxesRepresentation" panel_widget="proxy_editor">
        <ProxyListDomain name="proxy_list">
          <Proxy group="representations" name="GridAxesRepresentation"/>
        </ProxyListDomain>
        <Hints>
          <ProxyEditorPropertyWidget property="GridAxesVisibility"/>
        </Hints>
      </ProxyProperty>
      <SubProxy command="SetSelectionRepresentation">
        <Proxy name="SelectionRepresentation" proxygroup="representations" proxyname="SelectionRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
          <Exception name="Color"/>
          <Exception name="LineWidth"/>
          <Exception name="Opacity"/>
          <Exception name="PointSize"/>
        </ShareProperties>
        <ExposedProperties>
          <Property exposed_name="SelectionColor" name="Color" panel_visibility="never"/>
          <Property exposed_name="SelectionOpacity" name="Opacity" panel_visibility="never"/>
          <Property exposed_name="SelectionUseOutline" name="UseOutline" panel_visibility="never"/>
          <Property exposed_name="SelectionRepresentation" name="Representation" panel_visibility="never"/>
          <Property exposed_name="SelectionPointSize" name="PointSize" panel_visibility="never"/>
          <Property exposed_name="SelectionLineWidth" name="LineWidth" panel_visibility="never"/>
          <Property exposed_name="SelectionCellLabelVisibility" name="CellLabelVisibility" panel_visibility="never"/>
          <PropertyGroup label="Cell Label Font" panel_visibility="never" panel_widget="FontEditor">
            <Property exposed_name="SelectionCellLabelBold" name="CellLabelBold" function="Bold"/>
            <Property exposed_name="SelectionCellLabelColor" name="CellLabelColor" function="Color"/>
            <Property exposed_name="SelectionCellLabelFontFamily" name="CellLabelFontFamily" function="Family"/>
            <Property exposed_name="SelectionCellLabelFontFile" name="CellLabelFontFile" function="File"/>
            <Property exposed_name="SelectionCellLabelFontSize" name="CellLabelFontSize" function="Size"/>
            <Property exposed_name="SelectionCellLabelItalic" name="CellLabelItalic" function="Italics"/>
            <Property exposed_name="SelectionCellLabelJustification" name="CellLabelJustification" function="Justification"/>
            <Property exposed_name="SelectionCellLabelOpacity" name="CellLabelOpacity" function="Opacity"/>
            <Property exposed_name="SelectionCellLabelShadow" name="CellLabelShadow" function="Shadow"/>
          </PropertyGroup>
          <Property exposed_name="SelectionCellLabelFormat" name="CellLabelFormat" panel_visibility="never"/>
          <Property exposed_name="SelectionPointLabelVisibility" name="PointLabelVisibility" panel_visibility="never"/>
          <Property exposed_name="SelectionMaximumNumberOfLabels" name="MaximumNumberOfLabels" panel_visibility="never"/>
          <PropertyGroup label="Point Label Font" panel_visibility="never" panel_widget="FontEditor">
            <Property exposed_name="SelectionPointLabelBold" name="PointLabelBold" function="Bold"/>
            <Property exposed_name="SelectionPointLabelColor" name="PointLabelColor" function="Color"/>
            <Property exposed_name="SelectionPointLabelFontFamily" name="PointLabelFontFamily" function="Family"/>
            <Property exposed_name="SelectionPointLabelFontFile" name="PointLabelFontFile" function="File"/>
            <Property exposed_name="SelectionPointLabelFontSize" name="PointLabelFontSize" function="Size"/>
            <Property exposed_name="SelectionPointLabelItalic" name="PointLabelItalic" function="Italics"/>
            <Property exposed_name="SelectionPointLabelJustification" name="PointLabelJustification" function="Justification"/>
            <Property exposed_name="SelectionPointLabelOpacity" name="PointLabelOpacity" function="Opacity"/>
            <Property exposed_name="SelectionPointLabelShadow" name="PointLabelShadow" function="Shadow"/>
          </PropertyGroup>
          <Property exposed_name="SelectionPointLabelFormat" name="PointLabelFormat" panel_visibility="never"/>
        </ExposedProperties>
      </SubProxy>
      <ProxyProperty name="PolarAxes" command="SetPolarAxesRepresentation" panel_visibility="advanced" panel_widget="proxy_editor">
        <ProxyListDomain name="proxy_list">
          <Proxy group="representations" name="PolarAxesRepresentation"/>
        </ProxyListDomain>
        <Hints>
          <ProxyEditorPropertyWidget property="Visibility"/>
        </Hints>
      </ProxyProperty>
      <PropertyGroup label="Annotations">
        <Property name="PolarAxes" panel_visibility="advanced"/>
      </PropertyGroup>
      <Documentation>ParaView&#x27;s default representation for showing any type of&#xa;      dataset in the render view.</Documentation>
      <InputProperty command="SetInputConnection" name="Input">
        <DataTypeDomain composite_data_supported="1" name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkGenericDataSet"/>
          <DataType value="vtkDataObjectTree" child_match="any">
            <DataType value="vtkDataSet"/>
            <DataType value="vtkGenericDataSet"/>
          </DataType>
        </DataTypeDomain>
        <InputArrayDomain attribute_type="cell" name="input_array_cell" optional="1"/>
        <InputArrayDomain attribute_type="point" name="input_array_point" optional="1"/>
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>
      <RepresentationType subproxy="SurfaceLICRepresentation" subtype="Surface" text="Surface LIC"/>
      <SubProxy>
        <Proxy name="SurfaceLICRepresentation" proxygroup="representations" proxyname="SurfaceLICRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="SurfaceLIC: Integrator">
            <Property name="SelectInputVectors"/>
            <Property name="NumberOfSteps"/>
            <Property name="StepSize"/>
            <Property name="NormalizeVectors"/>
            <Property name="EnhancedLIC"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Rendering">
            <Property name="ColorMode"/>
            <Property name="LICIntensity"/>
            <Property name="MapModeBias"/>
            <Property name="EnhanceContrast"/>
            <Property name="LowLICContrastEnhancementFactor"/>
            <Property name="HighLICContrastEnhancementFactor"/>
            <Property name="LowColorContrastEnhancementFactor"/>
            <Property name="HighColorContrastEnhancementFactor"/>
            <Property name="AntiAlias"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Fragment masking">
            <Property name="MaskOnSurface"/>
            <Property name="MaskThreshold"/>
            <Property name="MaskIntensity"/>
            <Property name="MaskColor"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Noise texture generator">
            <Property name="GenerateNoiseTexture"/>
            <Property name="NoiseType"/>
            <Property name="NoiseTextureSize"/>
            <Property name="NoiseGrainSize"/>
            <Property name="MinNoiseValue"/>
            <Property name="MaxNoiseValue"/>
            <Property name="NumberOfNoiseLevels"/>
            <Property name="ImpulseNoiseProbability"/>
            <Property name="ImpulseNoiseBackgroundValue"/>
            <Property name="NoiseGeneratorSeed"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Parallelization">
            <Property name="CompositeStrategy"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Interactivity">
            <Property name="UseLICForLOD"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="SurfaceLIC: Benchmark">
            <Property name="WriteLog"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Surface LIC"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </PVRepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
