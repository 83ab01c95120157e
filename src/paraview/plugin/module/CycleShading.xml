<ServerManagerConfiguration>
  <!-- The Cycle Shading plugin (docs/paraview.md). The preset list must be core::preset_names():
       tests/paraview/paraview_plugin_test.cpp checks it. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="CycleShadingRepresentation"
                         class="vtkCycleShadingRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        Cycle shading (Weiskopf and Hauser, GI 2005) from cycleshade: highlight stripes
        that recur over the whole surface, so that dents, creases and curvature jumps show
        as kinks in them. Triangles are shaded by their point normals; lines by their point
        normals taken as tangents (Eq. 7 and 8), which the Line Tangents filter makes.
      </Documentation>
      <StringVectorProperty name="CycleShadingPreset" label="Preset" command="SetCycleShadingPreset"
                            number_of_elements="1" default_values="default">
        <StringListDomain name="list">
          <String value="default"/>
          <String value="phong"/>
          <String value="fig8a"/>
          <String value="fig8b"/>
          <String value="fig8c"/>
          <String value="fig8d"/>
          <String value="assessment"/>
          <String value="kinks"/>
          <String value="visualization"/>
          <String value="hatched"/>
          <String value="zebra"/>
          <String value="inspect"/>
        </StringListDomain>
        <Documentation>cycleshade's parameter set (docs/cli.md); the properties below change it.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="CycleShadingMode" label="Mode" command="SetCycleShadingMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Preset's"/>
          <Entry value="1" text="Cycle"/>
          <Entry value="2" text="Hatched"/>
          <Entry value="3" text="Zebra"/>
          <Entry value="4" text="Phong"/>
          <Entry value="5" text="Cool/warm"/>
          <Entry value="6" text="Isophotes"/>
          <Entry value="7" text="Highlight lines"/>
        </EnumerationDomain>
        <Documentation>The pattern (as cycleshade's --mode): Phong and cool/warm are plain illumination; isophotes are lines of constant N.L, highlight lines those of linear lights far away (docs/model.md).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CycleSpacing" label="Cycle Spacing" command="SetCycleSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Spacing of the cycle maxima in degrees; 0: the preset's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CycleWidth" label="Cycle Width" command="SetCycleWidth"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Width of the cycle prototype in degrees; 0: the preset's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CycleProfile" label="Cycle Profile" command="SetCycleProfile"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Preset's"/>
          <Entry value="1" text="Hat"/>
          <Entry value="2" text="Box"/>
          <Entry value="3" text="Gauss"/>
          <Entry value="4" text="Ramp"/>
        </EnumerationDomain>
        <Documentation>The shape of each maximum (the prototype).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HatchSpacing" label="Hatch Spacing" command="SetHatchSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Spacing of the hatching maxima in degrees; 0: the preset's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HatchWidth" label="Hatch Width" command="SetHatchWidth"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Width of the hatching prototype in degrees; 0: the preset's.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CycleLightDirection" label="Light Direction" command="SetCycleLightDirection"
                            number_of_elements="3" default_values="0.5 0.7 1.0">
        <Documentation>Towards the light: in camera coordinates (x right, y up, z to the viewer) or the world's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CycleLightFixedTo" label="Light Fixed To" command="SetCycleLightFixedTo"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Camera"/>
          <Entry value="1" text="World"/>
        </EnumerationDomain>
        <Documentation>Camera: the stripes stay as the model turns (the paper's setting). World: they move over it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CyclePatternAntiAliasing" label="Pattern Anti-Aliasing" command="SetCyclePatternAntiAliasing"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Widen the stripes where they come closer than the spacing below (the model's mapping hierarchy).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CycleAntiAliasingSpacing" label="Anti-Aliasing Spacing" command="SetCycleAntiAliasingSpacing"
                            number_of_elements="1" default_values="8">
        <DoubleRangeDomain name="range" min="0.5" max="1000"/>
        <Documentation>With anti-aliasing: maxima at least this many pixels apart.</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds the Cycle Shading representation type.</Documentation>
      <RepresentationType subproxy="CycleShadingRepresentation" text="Cycle Shading"/>
      <SubProxy>
        <Proxy name="CycleShadingRepresentation" proxygroup="representations" proxyname="CycleShadingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Cycle Shading">
            <Property name="CycleShadingPreset"/>
            <Property name="CycleShadingMode"/>
            <Property name="CycleSpacing"/>
            <Property name="CycleWidth"/>
            <Property name="CycleProfile"/>
            <Property name="HatchSpacing"/>
            <Property name="HatchWidth"/>
            <Property name="CycleLightDirection"/>
            <Property name="CycleLightFixedTo"/>
            <Property name="CyclePatternAntiAliasing"/>
            <Property name="CycleAntiAliasingSpacing"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Cycle Shading"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the Cycle Shading representation type.</Documentation>
      <RepresentationType subproxy="CycleShadingRepresentation" text="Cycle Shading"/>
      <SubProxy>
        <Proxy name="CycleShadingRepresentation" proxygroup="representations" proxyname="CycleShadingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Cycle Shading">
            <Property name="CycleShadingPreset"/>
            <Property name="CycleShadingMode"/>
            <Property name="CycleSpacing"/>
            <Property name="CycleWidth"/>
            <Property name="CycleProfile"/>
            <Property name="HatchSpacing"/>
            <Property name="HatchWidth"/>
            <Property name="CycleLightDirection"/>
            <Property name="CycleLightFixedTo"/>
            <Property name="CyclePatternAntiAliasing"/>
            <Property name="CycleAntiAliasingSpacing"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Cycle Shading"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the Cycle Shading representation type.</Documentation>
      <RepresentationType subproxy="CycleShadingRepresentation" text="Cycle Shading"/>
      <SubProxy>
        <Proxy name="CycleShadingRepresentation" proxygroup="representations" proxyname="CycleShadingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Cycle Shading">
            <Property name="CycleShadingPreset"/>
            <Property name="CycleShadingMode"/>
            <Property name="CycleSpacing"/>
            <Property name="CycleWidth"/>
            <Property name="CycleProfile"/>
            <Property name="HatchSpacing"/>
            <Property name="HatchWidth"/>
            <Property name="CycleLightDirection"/>
            <Property name="CycleLightFixedTo"/>
            <Property name="CyclePatternAntiAliasing"/>
            <Property name="CycleAntiAliasingSpacing"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Cycle Shading"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
    <Extension name="StructuredGridRepresentation">
      <Documentation>Adds the Cycle Shading representation type.</Documentation>
      <RepresentationType subproxy="CycleShadingRepresentation" text="Cycle Shading"/>
      <SubProxy>
        <Proxy name="CycleShadingRepresentation" proxygroup="representations" proxyname="CycleShadingRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation"/>
        <ExposedProperties>
          <PropertyGroup label="Cycle Shading">
            <Property name="CycleShadingPreset"/>
            <Property name="CycleShadingMode"/>
            <Property name="CycleSpacing"/>
            <Property name="CycleWidth"/>
            <Property name="CycleProfile"/>
            <Property name="HatchSpacing"/>
            <Property name="HatchWidth"/>
            <Property name="CycleLightDirection"/>
            <Property name="CycleLightFixedTo"/>
            <Property name="CyclePatternAntiAliasing"/>
            <Property name="CycleAntiAliasingSpacing"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Representation" value="Cycle Shading"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="LineTangents" class="vtkLineTangents" label="Line Tangents">
      <Documentation short_help="Unit tangents of polylines as their point normals.">
        Gives the points of polylines (stream lines, path lines) their unit tangents as
        Float32 point normals named Tangents, for the Cycle Shading representation's line
        shading (Eq. 7 and 8 of cycle shading).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Cycle Shading"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
