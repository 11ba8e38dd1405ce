<ServerManagerConfiguration>
  <!--
    SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
    SPDX-License-Identifier: BSD-3-Clause

    The ParaView face of DiscreteSurfaceRemesher::Filters: both public filters,
    every parameter of their headers as a property, in Filters > Remeshing.
  -->
  <ProxyGroup name="filters">
    <SourceProxy class="vtkDiscreteSurfaceRemesher"
                 name="DiscreteSurfaceRemesher"
                 label="Discrete Surface Remesher">
      <Documentation
        short_help="Regrid a triangulated surface with an advancing front, keeping its features."
        long_help="Makes a new triangulation of a surface known only as triangles, with edges of a chosen length, after R. Löhner, Regridding surface triangulations (1996).">
        The input is first prepared and split by its features (ridges steeper
        than the feature angle, boundaries, non-manifold edges, borders of a
        region array) into patches bounded by lines between corners. Every line
        is discretised at the target edge length, then every patch is meshed by
        an advancing front whose new points are projected onto that patch of
        the input. Ridges, corners, boundaries and region borders are kept; the
        new points lie on the input triangles. The input's point data is
        interpolated onto the new points and its cell data copied from the
        face under each new triangle. Output arrays: cell PatchId, optionally
        HostFaceId and HostBarycentric; field data with the feature counts and
        the quality of the result (MeanQuality, MinimumQuality, MinimumAngle,
        MaximumAngle, LowQualityFraction, EdgesInBand, TargetEdgeLength). A
        patch the front cannot close is an error naming the patch, and the
        output is then empty.
      </Documentation>
      <InputProperty command="SetInputConnection" port_index="0" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="region_array" attribute_type="cell" number_of_components="1"
                          optional="1" />
        <InputArrayDomain name="size_array" attribute_type="point" number_of_components="1"
                          optional="1" />
        <Documentation>The surface to remesh: polygonal data. Polygons are split
        into triangles, triangle strips unrolled; vertex and line cells are put
        aside with a warning.</Documentation>
      </InputProperty>
      <InputProperty command="SetInputConnection" port_index="1" name="FeatureEdges"
                     label="Feature Edges" panel_visibility="advanced">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Optional line cells marking extra feature edges, kept as
        lines of the new mesh: each segment whose two ends lie on points of the
        surface joined by an edge makes that edge a feature edge. Default
        none.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <InputProperty command="SetInputConnection" port_index="2" name="BackgroundMesh"
                     label="Background Mesh" panel_visibility="advanced">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="background_array" attribute_type="point"
                          number_of_components="1" optional="1" />
        <Documentation>Optional dataset (a volume mesh of a previous solution,
        an image of a distance field) whose point array Background Array holds
        desired edge lengths: interpolated on the surface, where it asks for
        less than the target the size follows it, as with Size Array. Default
        none.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty command="SetBackgroundArrayName"
                            name="BackgroundArrayName"
                            label="Background Array"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <ArrayListDomain name="array_list" input_domain_name="background_array" none_string="">
          <RequiredProperties>
            <Property function="Input" name="BackgroundMesh" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The one-component point array of the Background Mesh
        that holds the desired edge lengths (absolute). Needed when a
        background mesh is given.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty command="AddSizeSource"
                            clean_command="RemoveAllSizeSources"
                            name="SizeSources"
                            label="Size Sources"
                            repeat_command="1"
                            number_of_elements_per_command="5"
                            number_of_elements="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" />
        <Documentation>Point sources of size, five numbers each: x, y, z,
        radius, size. Within the radius of the point the edge length is at
        most the size (absolute), and beyond it grows back by at most Size
        Gradation per unit distance. Default none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetRelativeEdgeLength"
                            name="RelativeEdgeLength"
                            label="Relative Edge Length"
                            number_of_elements="1"
                            default_values="0.02">
        <DoubleRangeDomain name="range" min="1e-6" max="1.0" />
        <Documentation>Desired edge length as a fraction of the input's
        bounding-box diagonal, so the default follows the data: 0.02 (diagonal
        / 50) gives a few thousand triangles on any input. Used while Target
        Edge Length is 0. Range [1e-6, 1]; default 0.02.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetTargetEdgeLength"
                            name="TargetEdgeLength"
                            label="Target Edge Length"
                            number_of_elements="1"
                            default_values="0">
        <BoundsDomain name="bounds" mode="scaled_extent" scale_factor="0.1">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>Desired edge length in the input's units, overriding
        Relative Edge Length when above 0. The slider spans 0 to a tenth of the
        longest side of the input's bounds. Default 0 (use Relative Edge
        Length); the length used is in the output's field data
        TargetEdgeLength.</Documentation>
        <Hints>
          <!-- Keep 0: the relative length follows the data in every client,
               also in scripts whose input has not been updated yet. -->
          <NoDefault />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetMinimumEdgeLength"
                            name="MinimumEdgeLength"
                            label="Minimum Edge Length"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Lower bound of the edge length, in the input's units;
        0 (default) means no bound.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetMaximumEdgeLength"
                            name="MaximumEdgeLength"
                            label="Maximum Edge Length"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Upper bound of the edge length, in the input's units;
        0 (default) means no bound.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetFeatureAngle"
                            name="FeatureAngle"
                            label="Feature Angle"
                            number_of_elements="1"
                            default_values="30.0">
        <DoubleRangeDomain name="range" min="0.0" max="180.0" />
        <Documentation>An edge whose two face normals differ by more than this
        angle (degrees) is a ridge, kept as a line of the new mesh. Range
        [0, 180]; default 30. 180 keeps no ridge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCornerAngle"
                            name="CornerAngle"
                            label="Corner Angle"
                            number_of_elements="1"
                            default_values="45.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="180.0" />
        <Documentation>A point where a feature line turns by more than this
        angle (degrees) is a corner, kept exactly in the new mesh. Range
        [0, 180]; default 45.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetDetectRidges"
                         name="DetectRidges"
                         label="Detect Ridges"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Marks ridges from the feature angle. Off keeps only
        boundary, non-manifold, region and user lines. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMergePoints"
                         name="MergePoints"
                         label="Merge Points"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Merges points closer than Relative Merge Tolerance times
        the bounding-box diagonal (STL files store each triangle's corners
        separately). Off keeps the input's points as they are. Default
        on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetRelativeMergeTolerance"
                            name="RelativeMergeTolerance"
                            label="Relative Merge Tolerance"
                            number_of_elements="1"
                            default_values="1e-6"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="0.01" />
        <Documentation>Merge distance as a fraction of the bounding-box
        diagonal; 0 merges exactly coincident points only. Range [0, 0.01];
        default 1e-6.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetRepairOrientation"
                         name="RepairOrientation"
                         label="Repair Orientation"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Makes the face orientation consistent across manifold
        edges (per connected component, the orientation of the larger area
        wins). Default on.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty command="SetRegionArrayName"
                            name="RegionArrayName"
                            label="Region Array"
                            number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list" input_domain_name="region_array" none_string="">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A one-component cell array of labels (STL solid labels,
        CFD patch ids, segmentation labels; values are rounded to integers)
        whose borders become lines of the new mesh. The empty entry (default)
        uses none.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty command="SetMinimumAngle"
                            name="MinimumAngle"
                            label="Minimum Angle"
                            number_of_elements="1"
                            default_values="30.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.0" max="60.0" />
        <Documentation>Smallest angle (degrees) the front asks of a new
        triangle before it relaxes its criteria. Range [1, 60]; default
        30.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSmoothingIterations"
                         name="SmoothingIterations"
                         label="Smoothing Iterations"
                         number_of_elements="1"
                         default_values="3"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="20" />
        <Documentation>Rounds of mesh improvement after the front closes:
        each swaps edges that bring valences closer to six, moves interior
        points towards the centre of their neighbours on the input surface,
        then swaps edges to raise the smallest angles (only between nearly
        coplanar triangles of one patch, never on a line). 0 keeps only the
        last swaps. Range [0, 20]; default 3.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty command="SetSizeArrayName"
                            name="SizeArrayName"
                            label="Size Array"
                            number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list" input_domain_name="size_array" none_string="">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A one-component point array of desired edge lengths, in
        the input's units (a size from an error estimate or a distance field).
        Where it asks for less than the target edge length, the size drops to
        it (never below a tenth of the target) and grows back by at most Size
        Gradation per unit distance; the target is the largest size. Points
        whose value is not a positive number ask for nothing. The empty entry
        (default) uses none.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty command="SetChordError"
                            name="ChordError"
                            label="Chord Error"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1.0" />
        <Documentation>The largest distance, as a fraction of the target edge
        length, by which the new mesh may leave the input where it curves (a
        triangle across a bump or a thin rounded part, a chord across a bent
        line). There the size drops (never below a tenth of the target) and
        grows back by at most Size Gradation per unit distance; elsewhere it
        stays uniform. 0 (the default) keeps the size uniform everywhere;
        0.1 keeps the mesh within about 0.1 h of a curved input. Range
        [0, 1].</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetAdaptiveSize"
                         name="AdaptiveSize"
                         label="Adaptive Size"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Smaller edges where the input's geometry needs them:
        where the surface curves, an edge turns it by at most Curvature
        Angle; where a line bends, its chords stay within h/20 of it. The size
        never drops below a tenth of the target (nor below the minimum edge
        length) and grows back by at most Size Gradation per unit distance.
        Follows the input more closely at the cost of more triangles. Default
        off (uniform size).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetCurvatureAngle"
                            name="CurvatureAngle"
                            label="Curvature Angle"
                            number_of_elements="1"
                            default_values="20.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1.0" max="90.0" />
        <Documentation>With Adaptive Size: the largest angle, in degrees, by
        which the surface may turn along one edge. Range [1, 90]; default
        20.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetStretchFactor"
                            name="StretchFactor"
                            label="Stretch Factor"
                            number_of_elements="1"
                            default_values="1.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100.0" />
        <Documentation>Elements this many times longer along the Stretch
        Direction (projected on the surface) than across it; every size is
        the length across. The quality in the report is measured on the
        surface squeezed by this factor along the direction. Range
        [0.01, 100]; default 1 (no stretching).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetStretchDirection"
                            name="StretchDirection"
                            label="Stretch Direction"
                            number_of_elements="3"
                            default_values="1.0 0.0 0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" />
        <Documentation>The direction along which elements are Stretch Factor
        times longer (need not be of unit length; not zero).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSizeGradation"
                            name="SizeGradation"
                            label="Size Gradation"
                            number_of_elements="1"
                            default_values="0.3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="2.0" />
        <Documentation>With Adaptive Size or a Chord Error: how fast the size may grow with
        distance (0.3: by 0.3 h over a distance h). Range [0.05, 2]; default
        0.3.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSmallPatchArea"
                            name="SmallPatchArea"
                            label="Small Patch Area"
                            number_of_elements="1"
                            default_values="0.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0" />
        <Documentation>Patches bounded by ridges whose area is below this
        many squared target edge lengths (and that are small across, so a
        narrow strip such as a chamfer stays) are merged into their
        neighbours: noise on scans and terrains makes islands of a few faces
        that the new mesh cannot show. Boundary, non-manifold, region and
        user lines are always kept. 0 keeps every patch. Range [0, 100];
        default 0.25.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetNarrowStripWidth"
                            name="NarrowStripWidth"
                            label="Narrow Strip Width"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="0.5" />
        <Documentation>A ridge that runs within this fraction of the target
        edge length of another line along its whole length (a chamfer or a
        rounded rim far narrower than a triangle) is not kept: the strip
        becomes one sharp edge instead of a row of slivers. The less sharp
        ridge goes; boundary, non-manifold, region and user lines always
        stay. 0 keeps every line (the default); 0.1 is a good value for CAD
        parts with edge breaks. Range [0, 0.5].</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDanglingLineLength"
                            name="DanglingLineLength"
                            label="Dangling Line Length"
                            number_of_elements="1"
                            default_values="2.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="100.0" />
        <Documentation>Dangling ridges (ridge lines inside a patch with a
        free end) shorter than this many target edge lengths are not kept as
        features. Lines that separate patches are always kept. 0 keeps every
        line. Range [0, 100]; default 2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetShortLineLength"
                            name="ShortLineLength"
                            label="Short Line Length"
                            number_of_elements="1"
                            default_values="0.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="0.5" />
        <Documentation>Lines between two corners shorter than this fraction
        of the target edge length (where a sliver face meets two others)
        give up their one segment: their two corners become one point, so no
        needle sits on it. A merge that would change a patch's boundary
        loops is refused. 0 keeps every line. Range [0, 0.5]; default
        0.2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCornerTurnLength"
                            name="CornerTurnLength"
                            label="Corner Turn Length"
                            number_of_elements="1"
                            default_values="0.0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1.0" />
        <Documentation>A point where a line turns by more than the corner
        angle is a corner only if the line also turns so over this fraction
        of the target edge length on each side: the jags of a scan's
        boundary are then no corners. 0 measures the turn at the point only.
        Range [0, 1]; default 0 (0.25 suits scans).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetRecoveryMode"
                         name="RecoveryMode"
                         label="Surface Recovery"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="None" value="0" />
          <Entry text="Closest Point" value="1" />
          <Entry text="Quadratic" value="2" />
          <Entry text="Cubic" value="3" />
        </EnumerationDomain>
        <Documentation>Where the new points go after the front closes (paper
        section 6). None: on the input's triangles. Closest Point: onto the
        nearest input vertex of their kind (for an input much finer than the
        new mesh). Quadratic: onto the quadratic triangle of their host face
        built from ridge-aware vertex normals (Hermite mid-side points).
        Cubic: onto the PN triangle built from the same normals. Points on
        feature lines follow a Hermite curve of the line, corners never move,
        and a move that would flip or degenerate a triangle is undone.
        Default None.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMeasureFidelity"
                         name="MeasureFidelity"
                         label="Measure Fidelity"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Measure the sampled two-sided distance between the
        new mesh and the input (field data DistanceMaxOutToIn,
        DistanceMeanOutToIn, DistanceMaxInToOut, DistanceMeanInToOut, also
        relative to the target edge length). Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGeneratePatchIds"
                         name="GeneratePatchIds"
                         label="Generate Patch Ids"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Adds the cell array PatchId: the patch (region between
        feature lines) each new triangle belongs to. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGenerateHostFaceIds"
                         name="GenerateHostFaceIds"
                         label="Generate Host Face Ids"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Adds the input face under each new point and triangle
        (point and cell array HostFaceId) and the barycentric coordinates of
        each new point in it (point array HostBarycentric). Default
        off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetOutputPointsPrecision"
                         name="OutputPointsPrecision"
                         label="Output Points Precision"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Single" value="0" />
          <Entry text="Double" value="1" />
          <Entry text="Same as input" value="2" />
        </EnumerationDomain>
        <Documentation>Precision of the output points: single (float), double,
        or that of the input (default).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Edge Length">
        <Property name="RelativeEdgeLength" />
        <Property name="TargetEdgeLength" />
        <Property name="MinimumEdgeLength" />
        <Property name="MaximumEdgeLength" />
        <Property name="SizeArrayName" />
        <Property name="BackgroundMesh" />
        <Property name="BackgroundArrayName" />
        <Property name="SizeSources" />
        <Property name="StretchFactor" />
        <Property name="StretchDirection" />
      </PropertyGroup>
      <PropertyGroup label="Features">
        <Property name="FeatureAngle" />
        <Property name="CornerAngle" />
        <Property name="CornerTurnLength" />
        <Property name="RegionArrayName" />
      </PropertyGroup>
      <PropertyGroup label="Front and Output">
        <Property name="MinimumAngle" />
        <Property name="GeneratePatchIds" />
        <Property name="GenerateHostFaceIds" />
        <Property name="OutputPointsPrecision" />
      </PropertyGroup>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Lines" index="1" />
      <Hints>
        <ShowInMenu category="Remeshing" />
      </Hints>
    </SourceProxy>
    <!-- End DiscreteSurfaceRemesher -->

    <SourceProxy class="vtkSurfaceFeatureRecovery"
                 name="SurfaceFeatureRecovery"
                 label="Surface Feature Recovery">
      <Documentation
        short_help="Find the ridges, corners, lines and patches of a triangulated surface."
        long_help="The first stage of the Discrete Surface Remesher on its own: the prepared surface split into patches, and the feature lines between corners.">
        The input is prepared as a host triangulation (polygons and strips
        split into triangles, coincident points merged, zero-area and duplicate
        faces dropped, face orientation made consistent). Then ridges (face
        normals differ by more than the feature angle), boundary and
        non-manifold edges, borders of a region array and the edges of an
        optional second input of line cells become feature edges; corners are
        found where lines end, meet or turn; lines run between corners; patches
        are the faces reached from one another across smooth edges. Output 0
        (Surface) is the prepared surface with cell arrays PatchId and
        InputCellId and point array Corner; output 1 (Lines) holds the lines as
        polylines with LineId, LineKind, Closed, Internal, PatchA and PatchB.
        Field data carries the counts (NumberOfPatches, NumberOfLines,
        NumberOfCorners, ...).
      </Documentation>
      <InputProperty command="SetInputConnection" port_index="0" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="region_array" attribute_type="cell" number_of_components="1"
                          optional="1" />
        <Documentation>The surface: polygonal data. Vertex and line cells are
        put aside with a warning.</Documentation>
      </InputProperty>
      <InputProperty command="SetInputConnection" port_index="1" name="FeatureEdges"
                     label="Feature Edges" panel_visibility="advanced">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Optional line cells marking extra feature edges: each
        segment whose two ends lie on points of the surface joined by an edge
        makes that edge a feature edge. Default none.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty command="SetFeatureAngle"
                            name="FeatureAngle"
                            label="Feature Angle"
                            number_of_elements="1"
                            default_values="30.0">
        <DoubleRangeDomain name="range" min="0.0" max="180.0" />
        <Documentation>An edge whose two face normals differ by more than this
        angle (degrees) is a ridge. Range [0, 180]; default 30.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCornerAngle"
                            name="CornerAngle"
                            label="Corner Angle"
                            number_of_elements="1"
                            default_values="45.0">
        <DoubleRangeDomain name="range" min="0.0" max="180.0" />
        <Documentation>A point where a line turns by more than this angle
        (degrees) is a corner. Range [0, 180]; default 45.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetDetectRidges"
                         name="DetectRidges"
                         label="Detect Ridges"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Marks ridges from the feature angle. Off keeps only
        boundary, non-manifold, region and user lines. Default on.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty command="SetRegionArrayName"
                            name="RegionArrayName"
                            label="Region Array"
                            number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list" input_domain_name="region_array" none_string="">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>A one-component cell array of labels (values rounded to
        integers) whose borders become lines. The empty entry (default) uses
        none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty command="SetMergePoints"
                         name="MergePoints"
                         label="Merge Points"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Merges points closer than Relative Merge Tolerance times
        the bounding-box diagonal (STL files store each triangle's corners
        separately). Off keeps the input's points as they are. Default
        on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetRelativeMergeTolerance"
                            name="RelativeMergeTolerance"
                            label="Relative Merge Tolerance"
                            number_of_elements="1"
                            default_values="1e-6"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="0.01" />
        <Documentation>Merge distance as a fraction of the bounding-box
        diagonal; 0 merges exactly coincident points only. Range [0, 0.01];
        default 1e-6.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetRepairOrientation"
                         name="RepairOrientation"
                         label="Repair Orientation"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Makes the face orientation consistent across manifold
        edges (per connected component, the orientation of the larger area
        wins). Default on.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Lines" index="1" />
      <Hints>
        <ShowInMenu category="Remeshing" />
      </Hints>
    </SourceProxy>
    <!-- End SurfaceFeatureRecovery -->
  </ProxyGroup>
</ServerManagerConfiguration>
