<ServerManagerConfiguration>
  <!-- The mapper's settings, as a proxy of its own: the representation below
       holds one as a subproxy and exposes these properties. -->
  <ProxyGroup name="mappers">
    <Proxy name="StochasticTetrahedraMapper"
           class="vtkStochasticTetrahedraMapper"
           processes="client|renderserver|dataserver">
      <Documentation short_help="Stochastic projected tetrahedra.">
        Sorting-free volume rendering of tetrahedra: every repetition draws
        each cell once, each fragment becomes an opaque particle with the
        probability given by its optical depth, and the mean of the
        repetitions converges to the emission-absorption integral.
      </Documentation>
      <IntVectorProperty name="RepetitionCount"
                         command="SetRepetitionCount"
                         number_of_elements="1"
                         default_values="32">
        <IntRangeDomain name="range" min="1" max="65536" />
        <Documentation>
          Repetitions (LR) drawn and averaged per still render, 1 to 65536
          (default 32). The noise falls as 1/sqrt(LR) with the Plain
          estimator, and faster with the others; the time grows as LR. With
          Progressive Refinement each further render adds this many.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DepthMode"
                         command="SetDepthMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sampled" />
          <Entry value="1" text="Front" />
          <Entry value="2" text="Middle" />
          <Entry value="3" text="Back" />
        </EnumerationDomain>
        <Documentation>
          Where a particle lies inside its cell. Sampled (the default) samples
          the depth of the nearest particle and stays correct where volumes
          overlap; Front, Middle and Back are the fixed depths of the
          original SPT, kept for comparison.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Estimator"
                         command="SetEstimator"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Plain" />
          <Entry value="1" text="Stratified" />
          <Entry value="2" text="Coverage" />
          <Entry value="3" text="Stratified Coverage" />
          <Entry value="4" text="Track Length" />
        </EnumerationDomain>
        <Documentation>
          How the repetitions become the image; every estimator converges to
          the same volume rendering integral. Plain is the paper's
          (independent random numbers, coverage from the particles).
          Stratified spreads each cell's random numbers evenly over the
          repetitions; Coverage adds one pass per frame that computes the
          exact opacity of every pixel and keeps only the colour from the
          particles. Stratified Coverage does both and needs several times
          fewer repetitions for the same error. Track Length (the default)
          also integrates the colour up to each repetition's nearest particle
          (one more pass per 16 repetitions) instead of sampling it: much less
          colour noise, most where volumes overlap.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the random numbers, 0 or more (default 0): a fixed seed
          gives the same image run after run, another seed another sample of
          the noise.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ProgressiveRefinement"
                         command="SetProgressiveRefinement"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          On (the default): every still render adds Repetition Count
          repetitions to the image while the camera, data and transfer
          functions stay unchanged, up to Maximum Repetition Count; any change
          starts afresh. Off: every render shows Repetition Count
          repetitions.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumRepetitionCount"
                         command="SetMaximumRepetitionCount"
                         number_of_elements="1"
                         default_values="1024">
        <IntRangeDomain name="range" min="1" max="1048576" />
        <Documentation>
          Upper bound of the repetitions progressive refinement accumulates,
          1 to 1048576 (default 1024).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AccumulatedRepetitionCount"
                         command="GetAccumulatedRepetitionCount"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          Read-only: repetitions in the last rendered image (of the first
          rank).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfDrawnCells"
                            command="GetNumberOfDrawnCells"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Read-only: cells drawn per repetition (of the first rank); cells
          whose scalar range maps to zero opacity are left out.
        </Documentation>
      </IdTypeVectorProperty>
      <!-- Issue 15: what depth compositing sends. -->
      <IdTypeVectorProperty name="CompositedBytes"
                            command="GetCompositedBytes"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          Read-only. Bytes the first rank handed to the depth-compositing
          collectives in the last render (every rank hands the same); 0 when
          serial or ordered.
        </Documentation>
      </IdTypeVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <!-- ParaView's unstructured-grid volume representation with the
         stochastic mapper as its only mapper. -->
    <RepresentationProxy name="StochasticVolumeRepresentation"
                         class="vtkStochasticVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UnstructuredGridVolumeRepresentation">
      <Documentation>
        Volume rendering of unstructured grids with stochastic projected
        tetrahedra. Multi-block inputs are merged into one grid first, so all
        blocks share one stochastic buffer.
      </Documentation>
      <StringVectorProperty name="SelectMapper"
                            override="1"
                            command="SetActiveVolumeMapper"
                            number_of_elements="1"
                            default_values="Stochastic tetra"
                            panel_visibility="never">
        <StringListDomain name="list">
          <String value="Stochastic tetra" />
        </StringListDomain>
        <Documentation>
          The volume mapper: always the stochastic one here.
        </Documentation>
      </StringVectorProperty>
      <!-- Issue 15: how the ranks of a parallel run are combined. -->
      <IntVectorProperty name="ParallelCompositing"
                         command="SetParallelCompositing"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ordered" />
          <Entry value="1" text="Depth, per repetition" />
          <Entry value="2" text="Depth, all repetitions at once" />
        </EnumerationDomain>
        <Documentation>
          How the ranks of a parallel run are combined. Ordered (the default):
          ParaView's ordered compositing; the cells are redistributed into convex
          spatial partitions (unless UseDataPartitions is on, which needs
          partitions separable in depth). Depth: every rank keeps and draws
          the cells it has, in any decomposition, and the nearest particle of
          each pixel is found across the ranks in every repetition: the same
          estimator as a serial render, with no data moved; one rank draws
          the image. "All repetitions at once" composites a frame's
          repetitions in fewer, larger messages.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TranslucentSurfaces"
                         command="SetTranslucentSurfaces"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          On (the default): the view's visible surface representations with
          Opacity below 1 (Surface, Surface With Edges; of any filter) are
          drawn in this volume's stochastic buffer, in depth order with the
          medium and unlit, and not by ParaView's translucent pass. The first
          visible volume of the view with this on takes them. Off: ParaView
          draws them, in front of or behind the whole volume.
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
          Read-only: surface representations the last render drew in this
          volume's buffer (of the first rank).
        </Documentation>
      </IntVectorProperty>
      <SubProxy command="SetStochasticMapper">
        <Proxy name="StochasticMapper"
               proxygroup="mappers"
               proxyname="StochasticTetrahedraMapper" />
        <ExposedProperties>
          <Property name="RepetitionCount" />
          <Property name="DepthMode" />
          <Property name="Estimator" />
          <Property name="Seed" />
          <Property name="ProgressiveRefinement" />
          <Property name="MaximumRepetitionCount" />
          <Property name="AccumulatedRepetitionCount" />
          <Property name="NumberOfDrawnCells" />
          <Property name="CompositedBytes" />
        </ExposedProperties>
      </SubProxy>
    </RepresentationProxy>

    <!-- "Stochastic Volume" next to "Volume" for unstructured grids and
         multi-block datasets of them. It shares the array, colour map,
         opacity function and transform with the other representations. -->
    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="StochasticVolumeRepresentation"
                          text="Stochastic Volume" />
      <SubProxy>
        <Proxy name="StochasticVolumeRepresentation"
               proxygroup="representations"
               proxyname="StochasticVolumeRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="SelectMapper" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Stochastic Tetrahedra">
            <Property name="RepetitionCount" />
            <Property name="DepthMode" />
            <Property name="Estimator" />
            <Property name="Seed" />
            <Property name="ProgressiveRefinement" />
            <Property name="MaximumRepetitionCount" panel_visibility="advanced" />
            <Property name="AccumulatedRepetitionCount" panel_visibility="advanced" />
            <Property name="NumberOfDrawnCells" panel_visibility="advanced" />
            <Property name="ParallelCompositing" panel_visibility="advanced" />
            <Property name="CompositedBytes" panel_visibility="advanced" />
            <Property name="TranslucentSurfaces" />
            <Property name="NumberOfTranslucentSurfaces" panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Stochastic Volume" />
            </Hints>
          </PropertyGroup>
          <!-- Shade where ParaView's Volume has it; the coefficients are the
               Surface's Lighting group (shared), shown for these representations. -->
          <PropertyGroup label="Volume Rendering">
            <Property name="Shade" />
            <Hints>
              <PropertyWidgetDecorator type="CompositeDecorator">
                <Expression type="or">
                  <PropertyWidgetDecorator type="GenericDecorator"
                                           mode="visibility"
                                           property="Representation"
                                           value="Stochastic Volume" />
                  <PropertyWidgetDecorator type="GenericDecorator"
                                           mode="visibility"
                                           property="Representation"
                                           value="Exact Volume (CPU)" />
                </Expression>
              </PropertyWidgetDecorator>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
