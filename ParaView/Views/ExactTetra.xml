<ServerManagerConfiguration>
  <!-- The exact CPU mapper and the "Exact Volume (CPU)" representation: a
       block of its own, next to StochasticTetra.xml's. -->
  <ProxyGroup name="mappers">
    <Proxy name="ExactTetrahedraMapper"
           class="vtkExactTetrahedraMapper"
           processes="client|renderserver|dataserver">
      <Documentation short_help="Exact volume rendering on the CPU.">
        The emission-absorption integral of every pixel's ray, exactly, on
        every core: for machines without a GPU (pvbatch on OSMesa or
        llvmpipe), where it is faster than stochastic projected tetrahedra
        and has no noise.
      </Documentation>
      <DoubleVectorProperty name="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="1e-05">
        <DoubleRangeDomain name="range" min="1e-12" max="0.1" />
        <Documentation>
          Absolute error allowed per colour channel in each pixel's integral.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InteractivePixelSize"
                         command="SetInteractivePixelSize"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Smallest block of pixels one ray stands for while interacting, when
          a full frame would take longer than the time allotted; 1 turns
          coarse interactive frames off. Still frames are always full
          resolution.
        </Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <RepresentationProxy name="ExactVolumeRepresentation"
                         class="vtkExactVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>
        Exact volume rendering of unstructured grids on the CPU.
      </Documentation>
      <StringVectorProperty name="SelectMapper"
                            override="1"
                            command="SetActiveVolumeMapper"
                            number_of_elements="1"
                            default_values="Exact tetra (CPU)"
                            panel_visibility="never">
        <StringListDomain name="list">
          <String value="Exact tetra (CPU)" />
        </StringListDomain>
        <Documentation>
          The volume mapper: always the exact one here.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TranslucentSurfaces"
                         command="SetTranslucentSurfaces"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          On (the default): the view's visible surface representations with
          Opacity below 1 (Surface, Surface With Edges; of any filter) are
          integrated exactly with this volume, each crossing in depth order
          with the medium, unlit, and not drawn by ParaView's translucent
          pass. The first visible volume of the view with this on takes them.
          Off: ParaView draws them.
        </Documentation>
      </IntVectorProperty>
      <!-- Lighting, as ParaView's Volume representation of image data has it:
           the same names, defaults and ranges; the coefficients are shared
           with the Surface representation's (its Lighting group). -->
      <IntVectorProperty name="Shade"
                         command="SetShade"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Off (the default): the volume emits its transfer function's colour.
          On: the colour is lit by one white headlight at the camera, with the
          scalar's gradient in each cell as the normal (two-sided) and the
          Ambient, Diffuse, Specular and Specular Power of the Lighting group.
          Opacity is not shaded.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Ambient"
                            command="SetAmbient"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With Shade on: the share of the colour that does not depend on the
          light, 0 to 1 (default 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse"
                            command="SetDiffuse"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With Shade on: the share of the colour scaled by the cosine between
          the normal and the light, 0 to 1 (default 1).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular"
                            command="SetSpecular"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With Shade on: the white highlight added where the normal faces the
          light, 0 to 1 (default 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower"
                            command="SetSpecularPower"
                            number_of_elements="1"
                            default_values="100.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          With Shade on: the exponent of the highlight, 0 to 100 (default
          100); larger values give a narrower highlight.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfTranslucentSurfaces"
                         command="GetNumberOfTranslucentSurfaces"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          Read-only: surface representations the last render integrated with
          this volume (of the first rank).
        </Documentation>
      </IntVectorProperty>
      <SubProxy command="SetExactMapper">
        <Proxy name="ExactMapper"
               proxygroup="mappers"
               proxyname="ExactTetrahedraMapper" />
        <ExposedProperties>
          <Property name="Tolerance" />
          <Property name="InteractivePixelSize" />
        </ExposedProperties>
      </SubProxy>
    </RepresentationProxy>

    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="ExactVolumeRepresentation"
                          text="Exact Volume (CPU)" />
      <SubProxy>
        <Proxy name="ExactVolumeRepresentation"
               proxygroup="representations"
               proxyname="ExactVolumeRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <!-- One TranslucentSurfaces for both volume representations of a
             display (StochasticTetra.xml is loaded first). -->
        <ShareProperties subproxy="StochasticVolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
          <Exception name="NumberOfTranslucentSurfaces" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Exact Volume (CPU)">
            <Property name="Tolerance" panel_visibility="advanced" />
            <Property name="InteractivePixelSize" panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Exact Volume (CPU)" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
