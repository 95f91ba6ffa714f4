// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOFFReader
 * @brief   Read Object File Format (.off) meshes, as written by CGAL and Geomview.
 *
 * vtkSlicemapOFFReader is a source (no input, one vtkPolyData output) that
 * reads ASCII OFF files. VTK 9.1 has no OFF reader; CGAL's meshes are
 * commonly stored in this format.
 *
 * Supported layout:
 * - A header keyword `[ST][C][N]OFF`: plain `OFF`, `COFF` (per-vertex
 *   colours, RGB or RGBA, or a single colour-map index), `NOFF` (per-vertex
 *   normals), `STOFF` (per-vertex texture coordinates) and their combinations
 *   such as `CNOFF`. The extra per-vertex values are checked to be numeric
 *   and skipped; only the positions are read.
 * - The counts `vertices faces [edges]` on the header line or on the next
 *   non-comment line. The edge count is ignored.
 * - One vertex a line (`x y z [extra values]`), then one face a line
 *   (`n i0 ... i(n-1) [colour values]`), as CGAL writes them. Extra values
 *   on a vertex line are checked to be numeric and ignored (a prefixed
 *   header requires at least the values it announces); trailing per-face
 *   colour values are ignored likewise. Data after the last face gives a
 *   warning. Faces of three or more vertices become Polys, two-vertex faces
 *   Lines, one-vertex faces Verts (so within the output, cells are ordered
 *   verts, lines, polys as usual for vtkPolyData).
 * - `#` starts a comment anywhere (to the end of the line); blank lines and
 *   any mix of spaces, tabs, LF, CRLF or CR line ends are accepted.
 *
 * `4OFF` (homogeneous coordinates), `nOFF` (n-dimensional) and binary OFF
 * are not supported and are refused with an error, as is anything that is
 * not an OFF file.
 *
 * Points are stored as double (VTK_DOUBLE) so that coordinates far from the
 * origin keep their precision.
 *
 * The whole file is read into memory and parsed with a locale-independent
 * tokenizer (std::from_chars), so meshes of millions of faces load quickly;
 * progress is reported through UpdateProgress.
 *
 * Bad input (missing or empty file, wrong header, negative counts, counts
 * that the file size cannot possibly hold, non-numeric tokens, truncated
 * vertex or face lists, face indices out of range) is reported with
 * vtkErrorMacro naming the file, the problem and the line, RequestData
 * returns 0 and the output is left empty. Absurd counts are refused before
 * anything is allocated.
 *
 * @sa vtkSTLReader vtkPLYReader vtkOBJReader
 */
#ifndef vtkSlicemapOFFReader_h
#define vtkSlicemapOFFReader_h

#include "vtkIOSlicemapGeometryModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKIOSLICEMAPGEOMETRY_EXPORT vtkSlicemapOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSlicemapOFFReader* New();
  vtkTypeMacro(vtkSlicemapOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the .off file to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Return 1 if the file exists and starts (after comments and blank lines)
   * with a header keyword this reader supports (`OFF`, `COFF`, `NOFF`,
   * `CNOFF`, `STOFF`, ...), 0 otherwise. Only the beginning of the file is
   * read.
   */
  static int CanReadFile(const char* filename);

protected:
  vtkSlicemapOFFReader();
  ~vtkSlicemapOFFReader() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName;

private:
  vtkSlicemapOFFReader(const vtkSlicemapOFFReader&) = delete;
  void operator=(const vtkSlicemapOFFReader&) = delete;
};

#endif
