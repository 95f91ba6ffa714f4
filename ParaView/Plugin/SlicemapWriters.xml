<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The OpenVDB writer, offered in File > Save Data for image data and by
       SaveData('x.vdb', ...). One file: under MPI the data is gathered on the
       first rank, which writes it. -->
  <ProxyGroup name="writers">
    <WriterProxy name="SlicemapOpenVDBWriter" class="vtkSlicemapOpenVDBWriter"
                 label="Slicemap OpenVDB Writer">
      <Documentation short_help="Write an image's scalars as a sparse OpenVDB grid (.vdb)."
                     long_help="Write one-component point scalars (such as Occupancy) as a sparse OpenVDB grid.">
        A voxel is active iff its value is not 0. Bool: one bit a voxel; Fog:
        a float grid of class fog volume, as Blender and Houdini expect. The
        image's extent and geometry are kept, so the Slicemap OpenVDB Reader
        gives the same image back.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <Documentation>The .vdb file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GridType" command="SetGridType"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bool" />
          <Entry value="1" text="Fog" />
          <Entry value="2" text="Labels" />
          <Entry value="3" text="LevelSet" />
        </EnumerationDomain>
        <Documentation>Bool grid (one bit a voxel), fog float grid, a label
          Int32Grid named "labels" (of a label volume's Labels, with the label
          table of the image's field data as the grid's metadata
          "slicemap_labels"), or a narrow-band level set of the image's
          SignedDistance (cubic voxels; background the band's clamp).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName"
                            number_of_elements="1" default_values="">
        <Documentation>The grid's name in the file (empty: the array's name).</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="OpenVDB (Slicemap)" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
