<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The voxelizer: vtkSlicemapAutoVoxelizer, vtkSlicemapVoxelizerBase's
       options (see its Doxygen page for the exact semantics) and the backend
       object it runs: the GPU one, the exact CGAL one, or Auto. It replaces the two
       proxies before it: Voxelize (GPU) and VoxelizeExact, now Voxelize with
       Backend Exact. VoxelizeExact is not kept as an alias: a derived proxy
       (base_proxyname) that overrides Backend's default crashes ParaView
       5.11's proxy merge (vtkSIProxyDefinitionManager::MergeProxyDefinition),
       and a copy of the whole definition would drift. -->
  <ProxyGroup name="filters">
    <SourceProxy name="Voxelize" class="vtkSlicemapAutoVoxelizer" label="Voxelize">
      <Documentation short_help="Voxelize a polygonal mesh (slicemaps on the GPU, or exactly with CGAL)."
                     long_help="Voxelize polygonal data into an image of 0/1 Occupancy point scalars, with slicemaps on the GPU or exactly on the CPU.">
        Rasterizes the input's triangles once into columns of bits (Eisemann and
        Décoret's slicemaps) on the GPU, or computes the same voxels with
        CGAL's exact predicates on the CPU (Backend; Auto picks the exact one
        on a software OpenGL renderer such as llvmpipe, where it is faster,
        and the GPU otherwise). Output 0 is an image whose points are the voxel
        centers, with unsigned char point scalars "Occupancy" (1 set, 0 empty).
        Surface sets the voxels whose column (the line through the center along
        the slicing axis) the surface crosses within the voxel; Solid fills the
        voxels whose center is inside (under the fill rule: Winding for an
        open mesh); Conservative sets every voxel a triangle touches. By default the grid
        covers the input's bounds grown by one voxel on each side.
      </Documentation>
      <OutputPort name="Occupancy" index="0" />
      <OutputPort name="Packed Slicemap" index="1" />
      <OutputPort name="Adaptive Grid" index="2" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
          <DataType value="vtkCompositeDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="label_arrays" attribute_type="cell"
                          number_of_components="1" optional="1" />
        <Documentation>
          The polygonal mesh or scene, or a multiblock (its blocks appended;
          other datasets by their outer surface). Polygons and strips are
          triangulated; lines and vertices are ignored.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Backend" command="SetBackend"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="GPU" />
          <Entry value="2" text="Exact" />
        </EnumerationDomain>
        <Documentation>
          Which voxelizer computes the volume; both give the same voxels up to
          ties (voxel centers or crossings within about 1/100 voxel of the
          surface). GPU: slicemaps on the OpenGL context (the render window's
          GPU). Exact: CGAL's exact predicates on the CPU, no OpenGL needed.
          Auto: Exact on a software renderer (Mesa's llvmpipe, softpipe,
          swrast) or without OpenGL, GPU otherwise; Last Backend says which ran.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions"
                         number_of_elements="3" default_values="0 0 0">
        <IntRangeDomain name="range" min="0 0 0" />
        <Documentation>
          Voxels along x, y and z, each positive; 0 0 0 (the default): Longest
          Dimension voxels along the longest side of the bounds, cubic voxels.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LongestDimension" command="SetLongestDimension"
                         number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          With Dimensions 0 0 0: the voxels along the longest side of the
          bounds (Model Bounds, else the input's before padding); the other
          axes get as many as cubic voxels need, at least 1.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Auto" />
          <Entry value="0" text="Surface" />
          <Entry value="1" text="Solid" />
          <Entry value="2" text="Conservative" />
        </EnumerationDomain>
        <Documentation>
          Auto (the default): Solid for a closed mesh (no open edge); Solid
          with Fill Rule Winding for an open mesh that encloses a volume
          (holes, cracks, soups; Conservative under Fill Rule Parity);
          Conservative for a sheet (an open surface whose holes take at least
          60% of its area). Surface: a voxel is set iff the surface crosses
          its column within the voxel's slice. Solid: iff its center is
          inside (see Fill Rule). Conservative: iff some triangle touches its
          box.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FillRule" command="SetFillRule"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Parity" />
          <Entry value="1" text="NonZero" />
          <Entry value="2" text="Winding" />
        </EnumerationDomain>
        <Documentation>
          Solid mode (and Auto) only. NonZero (the default): a center is
          inside when the winding number around it is not 0 (the union of
          overlapping closed parts; inward-facing parts that lie in no other
          are reversed). Parity: when its column crosses the surface an odd
          number of times below it. Winding: when the generalized winding
          number around it exceeds 1/2 (Jacobson et al. 2013): solids of
          meshes with holes, cracks and soups; NonZero on closed meshes, bit
          for bit (open meshes: the uniform grid only). Auto uses Winding for
          an open mesh unless this is Parity.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Mode" value="1" />
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Mode" value="3" />
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="GridType" command="SetGridType"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform" />
          <Entry value="1" text="Adaptive" />
        </EnumerationDomain>
        <Documentation>
          Uniform, or Adaptive (the paper's deformed grid): each column's
          slices are spread between its own first and last crossing. The
          adaptive occupancy is in index space; the Adaptive Grid output
          places its voxel centers. Not with Conservative or Fuse Axes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlicingAxis" command="SetSlicingAxis"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X" />
          <Entry value="1" text="Y" />
          <Entry value="2" text="Z" />
        </EnumerationDomain>
        <Documentation>
          The axis of the columns along which the slices are counted.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FuseAxes" command="SetFuseAxes"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Voxelize along x, y and z and combine: OR in surface and
          conservative mode, a 2-of-3 vote in solid mode (robust where a mesh
          has holes). Costs three slicemaps.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ModelBounds" command="SetModelBounds"
                            number_of_elements="6" default_values="0 0 0 0 0 0">
        <Documentation>
          Grid bounds (xmin, xmax, ymin, ymax, zmin, zmax). min &gt;= max on
          every axis (the default): the input's bounds grown by Bounds Padding
          voxels. Bounds clip what lies outside.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BoundsPadding" command="SetBoundsPadding"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Voxels added on each side of the input's bounds when Model Bounds
          are not given (0: tight bounds).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="AttributeArrays" label="Attribute Arrays"
                            command="AddAttributeArray"
                            clean_command="RemoveAllAttributeArrays"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>
          Point or cell arrays of the input (colours, scalars, vectors) carried
          into the voxels its surface touches (the conservative shell, whatever
          the Mode, the same with either Backend), as point arrays of the same
          names and components on the Occupancy output: unsigned char colours
          stay unsigned char, other arrays become float. A cell array gives
          each touching triangle its cell's value; a point array is
          interpolated at the triangle's closest point to the voxel center.
          Names are looked up in the point data first; a missing one is an
          error listing the arrays there are.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="AttributeReduction" command="SetAttributeReduction"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean" />
          <Entry value="1" text="Max" />
          <Entry value="2" text="Min" />
          <Entry value="3" text="Area" />
        </EnumerationDomain>
        <Documentation>
          How the values of the triangles touching a voxel combine, per
          component: their mean, maximum, minimum, or Area: the mean weighted
          by the area of each triangle inside the voxel.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AttributeFillValue" command="SetAttributeFillValue"
                            number_of_elements="1" default_values="0">
        <Documentation>
          The attribute arrays' value in the voxels off the shell (rounded and
          clamped to 0..255 for colours).
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Surface Attributes">
        <Property name="AttributeArrays" />
        <Property name="AttributeReduction" />
        <Property name="AttributeFillValue" />
      </PropertyGroup>
      <IntVectorProperty name="GenerateVolumeFraction" label="Volume Fraction"
                         command="SetGenerateVolumeFraction"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also produce the float point array VolumeFraction on the Occupancy
          output: the exact fraction of each voxel's box inside the solid
          under the Fill Rule (0 and 1 exactly off the surface; the sum times
          the voxel volume is the mesh's volume). With labels, a labelled
          voxel's fraction is that of its own label's part, a label-0 voxel's
          that of the whole input; the label table gains each part's exact
          volume (LabelFractionVolumes). Solid mode (or Auto on a closed
          mesh), closed meshes (every part closed) and the uniform grid only:
          anything else is refused with an error.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateSignedDistance" label="Signed Distance"
                         command="SetGenerateSignedDistance"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also the float point array SignedDistance on the Occupancy output:
          the Euclidean distance from each voxel center to the surface, in
          world units, negative exactly where Occupancy is set (the solid's
          sign), exact within Distance Band voxels and clamped to that beyond.
          Needs a solid: Mode Solid, or Auto on a closed mesh (Surface and
          Conservative are refused); the uniform grid, no labels.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DistanceBand" label="Distance Band"
                            command="SetDistanceBand"
                            number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The half-width of the exact band, in voxels of the largest spacing
          (default 3; more than 0, at most the grid's diagonal). The whole grid
          (SetDistanceBandToAll) is set from Python or the command line
          (--band all).
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Signed Distance">
        <Property name="GenerateSignedDistance" />
        <Property name="DistanceBand" />
      </PropertyGroup>
      <IntVectorProperty name="CheckClosed" command="SetCheckClosed"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Solid mode: count open and non-manifold edges first and warn when
          there are any (a parity or nonzero solid is undefined for an open
          mesh; Winding fills it and names its holes instead).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeneratePackedSlicemap" command="SetGeneratePackedSlicemap"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Fill the Packed Slicemap output: one bit a voxel, 32 slices an
          unsigned int, (nu, nv, words) with field data "SlicingAxis".
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateAdaptiveGrid" command="SetGenerateAdaptiveGrid"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Adaptive grids: fill the Adaptive Grid output (a structured grid of
          the voxel centers at their true positions; a float point a voxel).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseSideOfTriangleMesh" command="SetUseSideOfTriangleMesh"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Exact backend only (the GPU backend ignores it). Solid mode, parity:
          classify each center with CGAL's Side_of_triangle_mesh instead of
          counting column crossings (for validation on small grids).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseConservativeFilter" command="SetUseConservativeFilter"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Exact backend only (the GPU backend ignores it). Conservative mode:
          test triangles against boxes in double with a proven error margin
          first, CGAL's exact predicates only near the margin (the same voxels,
          faster); off: CGAL for every box.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LabelSource" command="SetLabelSource"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Blocks" />
          <Entry value="2" text="Cell Array" />
          <Entry value="3" text="Components" />
        </EnumerationDomain>
        <Documentation>
          A label volume: "Labels" point scalars (0 background), "Occupancy"
          beside them, the label table in field data. Blocks: block i of a
          multiblock is label i + 1; Cell Array: the integer cell array Label
          Array's values; Components: the connected components. Each label is
          the solid (or surface) of its own triangles on the one grid.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LabelArrayName" command="SetLabelArrayName"
                            number_of_elements="1">
        <ArrayListDomain name="array_list" attribute_type="cell"
                         input_domain_name="label_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="LabelSource" value="2" />
        </Hints>
        <Documentation>
          Label Source Cell Array: the integer cell array whose values are the
          labels (0: not voxelized; negative values and floats refused).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OverlapPolicy" command="SetOverlapPolicy"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Last" />
          <Entry value="1" text="First" />
          <Entry value="2" text="Smallest" />
          <Entry value="3" text="Priority" />
        </EnumerationDomain>
        <Documentation>
          Which label a voxel claimed by several labels gets: the later
          (Last), the earlier (First), the one whose own solid has the fewest
          voxels (Smallest: thin parts survive), or the first listed in Label
          Priority (Priority; labels not listed rank below, as Last).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="LabelPriority" command="AddLabelPriority"
                            clean_command="RemoveAllLabelPriorities" number_of_elements="0"
                            repeat_command="1" number_of_elements_per_command="1"
                            use_index="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="OverlapPolicy" value="3" />
        </Hints>
        <Documentation>Overlap Policy Priority: labels, highest first.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Labels">
        <Property name="LabelSource" />
        <Property name="LabelArrayName" />
        <Property name="OverlapPolicy" />
        <Property name="LabelPriority" />
      </PropertyGroup>
      <IdTypeVectorProperty name="NumberOfLabels" command="GetNumberOfLabels"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Labels in the last update's label table (0 without labels).</Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="NumberOfContestedVoxels" command="GetNumberOfContestedVoxels"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Voxels claimed by more than one label in the last update.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="LastBackend" command="GetLastBackend"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The backend of the last update: 1 GPU, 2 Exact (0 before any).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolvedMode" command="GetResolvedMode"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          The mode of the last update (Auto decided): 0 Surface, 1 Solid,
          2 Conservative (-1 before any).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolvedFillRule" command="GetResolvedFillRule"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          The fill rule of the last update (Auto decided: Winding for an open
          mesh): 0 Parity, 1 NonZero, 2 Winding (-1 before any).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfBoundaryLoops" command="GetNumberOfBoundaryLoops"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          The loops the open edges form in the last winding solid's input, each
          closed by a cap (-1 where the winding rule did not run).
        </Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="CapAreaFraction" command="GetCapAreaFraction"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The caps' area over the mesh's (-1 where the winding rule did not
          run); at least 0.6: a sheet, kept Conservative by Auto.
        </Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="NumberOfWindingSamples" command="GetNumberOfWindingSamples"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>
          The voxel centers near the holes where the caps' winding number was
          sampled (0 on a closed mesh and far from small holes; -1 where the
          winding rule did not run).
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="ResolvedDimensions" command="GetResolvedDimensions"
                         number_of_elements="3" default_values="0 0 0"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The voxels along x, y and z of the last update.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfOccupiedVoxels" command="GetNumberOfOccupiedVoxels"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Set voxels of the last update.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="SolidVolume" command="GetSolidVolume"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>Volume of the set voxels of the last solid update.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Slicemap" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
