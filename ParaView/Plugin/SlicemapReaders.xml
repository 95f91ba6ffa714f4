<!-- SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- Readers, registered for their extensions in File > Open and
       OpenDataFile(). -->
  <ProxyGroup name="sources">
    <SourceProxy name="SlicemapOFFReader" class="vtkSlicemapOFFReader"
                 label="Slicemap OFF Reader">
      <Documentation short_help="Read an Object File Format mesh (.off)."
                     long_help="Read an Object File Format mesh (.off, as CGAL's data sets use) as polygonal data.">
        OFF and COFF files, polygons of any size; a malformed file is refused
        with an error naming the line.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .off file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format (Slicemap)" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="SlicemapOpenVDBReader" class="vtkSlicemapOpenVDBReader"
                 label="Slicemap OpenVDB Reader">
      <Documentation short_help="Read a grid of an OpenVDB file (.vdb) as an image."
                     long_help="Read a bool or float grid of an OpenVDB file (.vdb) as image data.">
        Gives back what the Slicemap OpenVDB writer wrote exactly (extent,
        geometry and array type from the grid's metadata); other files'
        grids over their active bounding box.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .vdb file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GridName" command="SetGridName"
                            number_of_elements="1" default_values="">
        <Documentation>The grid to read (empty: the first).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="vdb" file_description="OpenVDB (Slicemap)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
