// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The exact backend into a tile sink (vtkSlicemapExactVoxelizer::ComputeSlicemapTiles)
// sends bands of whole rows within the sink's MaximumTileWords (at least a row),
// every column once, whose words equal the packed slicemap of a dense update bit
// for bit: bunny00 and a random union, surface, solid (parity and nonzero) and
// conservative, all three slicing axes, bands of one row, of a few rows and one
// band; an open mesh warns once, with the whole grid's count of odd columns.
#include "SlicemapRandomShapes.h"
#include "SlicemapTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSlicemapExactVoxelizer.h"
#include "vtkSlicemapGrid.h"
#include "vtkSlicemapTileSink.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using SlicemapTest::Expect;

// The tiles put back into the grid's word-plane layout, and what they looked like.
class CollectingSink : public vtkSlicemapTileSink
{
public:
  bool BeginGrid(const vtkSlicemapGrid& grid, std::string&) override
  {
    this->NU = grid.NU();
    this->NV = grid.NV();
    this->WordsPerColumn = grid.WordsPerColumn();
    this->Words.assign(this->WordsPerColumn * this->NU * this->NV, 0u);
    this->Seen.assign(static_cast<size_t>(this->NU) * this->NV, 0);
    this->Tiles = 0;
    this->TooLarge = false;
    return true;
  }

  bool AddTile(int u0, int v0, int width, int height, const uint32_t* words, std::string&) override
  {
    const vtkIdType tileWords = this->WordsPerColumn * width * height;
    this->TooLarge |= this->MaximumTileWords > 0 && tileWords > this->MaximumTileWords &&
      height > 1; // a single row is the smallest band
    for (vtkIdType w = 0; w < this->WordsPerColumn; ++w)
    {
      for (int y = 0; y < height; ++y)
      {
        for (int x = 0; x < width; ++x)
        {
          this->Words[(w * this->NV + v0 + y) * this->NU + u0 + x] =
            words[(w * height + y) * width + x];
        }
      }
    }
    for (int y = 0; y < height; ++y)
    {
      for (int x = 0; x < width; ++x)
      {
        ++this->Seen[static_cast<size_t>(v0 + y) * this->NU + u0 + x];
      }
    }
    ++this->Tiles;
    return true;
  }

  int NU = 0, NV = 0;
  vtkIdType WordsPerColumn = 0;
  std::vector<uint32_t> Words;
  std::vector<int> Seen;
  int Tiles = 0;
  bool TooLarge = false;
};

constexpr int PARITY = vtkSlicemapExactVoxelizer::PARITY;

void Configure(
  vtkSlicemapExactVoxelizer* voxelizer, vtkPolyData* mesh, int mode, int axis, int fillRule)
{
  voxelizer->SetInputData(mesh);
  voxelizer->SetDimensions(37, 45, 70);
  voxelizer->SetMode(mode);
  voxelizer->SetSlicingAxis(axis);
  voxelizer->SetFillRule(fillRule);
}

// One configuration: the dense update's packed words against the tiles' for
// each band size; the words of one row are NU x WordsPerColumn.
void CompareTiles(vtkPolyData* mesh, const std::string& name, int mode, int axis, int fillRule)
{
  vtkNew<vtkSlicemapExactVoxelizer> dense;
  Configure(dense, mesh, mode, axis, fillRule);
  dense->GeneratePackedSlicemapOn();
  dense->Update();
  vtkDataArray* packed = dense->GetOutput(1)->GetPointData()->GetScalars();
  Expect(packed != nullptr, name + ": dense packed slicemap");
  if (!packed)
  {
    return;
  }
  const int dims[3] = { 37, 45, 70 };
  const int nu = dims[axis == 0 ? 1 : 0], nv = dims[axis == 2 ? 1 : 2]; // vtkSlicemapGrid's u, v
  const vtkIdType rowWords = nu * ((dims[axis] + 31) / 32);
  const vtkIdType limits[3] = { rowWords, 3 * rowWords + rowWords / 2, 0 };
  const int expectedTiles[3] = { nv, (nv + 2) / 3, 1 };
  for (int l = 0; l < 3; ++l)
  {
    CollectingSink sink;
    sink.MaximumTileWords = limits[l];
    vtkNew<vtkSlicemapExactVoxelizer> tiled;
    Configure(tiled, mesh, mode, axis, fillRule);
    tiled->SetTileSink(&sink);
    tiled->Update();
    vtkIdType differ = static_cast<vtkIdType>(sink.Words.size()) != packed->GetNumberOfValues();
    for (size_t i = 0; !differ && i < sink.Words.size(); ++i)
    {
      differ += sink.Words[i] != static_cast<uint32_t>(packed->GetVariantValue(i).ToUnsignedInt());
    }
    const std::string what = name + " limit " + std::to_string(limits[l]) + ": ";
    std::printf("%-44s %3d tiles, %lld words differ\n", what.c_str(), sink.Tiles,
      static_cast<long long>(differ));
    Expect(differ == 0, what + "tiles = dense packed words");
    Expect(sink.Tiles == expectedTiles[l], what + "bands of the rows the limit allows");
    Expect(!sink.TooLarge, what + "no band over the limit");
    Expect(std::count(sink.Seen.begin(), sink.Seen.end(), 1) ==
        static_cast<std::ptrdiff_t>(sink.Seen.size()),
      what + "every column once");
    Expect(tiled->GetNumberOfOccupiedVoxels() == dense->GetNumberOfOccupiedVoxels() &&
        tiled->GetNumberOfOddColumns() == dense->GetNumberOfOddColumns(),
      what + "the same statistics");
  }
}

// bunny00 without the triangles of its top (z).
vtkSmartPointer<vtkPolyData> WithoutTop(vtkPolyData* bunny)
{
  vtkNew<vtkCellArray> polys;
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  const double top = bunny->GetBounds()[5] - 0.05;
  auto iter = vtk::TakeSmartPointer(bunny->GetPolys()->NewIterator());
  for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell())
  {
    iter->GetCurrentCell(n, ids);
    if (bunny->GetPoint(ids[0])[2] < top)
    {
      polys->InsertNextCell(n, ids);
    }
  }
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->SetPoints(bunny->GetPoints());
  open->SetPolys(polys);
  return open;
}

// The open bunny on a grid reaching past it along z: the last rows that hold
// triangles have odd columns and the rows above none. Tiles warn once, naming
// every column, and count the odd columns of a dense update.
void CheckOpenMeshWarning(vtkPolyData* open)
{
  vtkNew<vtkSlicemapExactVoxelizer> dense;
  Configure(dense, open, vtkSlicemapExactVoxelizer::SOLID, 0, PARITY);
  dense->SetModelBounds(-0.6, 0.6, -0.6, 0.6, -0.6, 0.6);
  dense->CheckClosedOff();
  dense->Update();
  for (int rows : { 1, 10 }) // a row: 45 columns (y) of 37 slices (x), 2 words each
  {
    CollectingSink sink;
    sink.MaximumTileWords = 45 * 2 * rows;
    vtkNew<vtkSlicemapExactVoxelizer> tiled;
    Configure(tiled, open, vtkSlicemapExactVoxelizer::SOLID, 0, PARITY);
    tiled->SetModelBounds(-0.6, 0.6, -0.6, 0.6, -0.6, 0.6);
    tiled->CheckClosedOff();
    tiled->SetTileSink(&sink);
    vtkNew<vtkTest::ErrorObserver> warnings;
    tiled->AddObserver(vtkCommand::WarningEvent, warnings);
    tiled->Update();
    const std::string message = warnings->GetWarningMessage();
    int openWarnings = 0; // the observer concatenates the messages
    for (size_t at = message.find("not closed"); at != std::string::npos;
         at = message.find("not closed", at + 1))
    {
      ++openWarnings;
    }
    const std::string what = "open mesh, " + std::to_string(rows) + " rows a band: ";
    std::printf("%s%d tiles, %lld odd columns (dense %lld), %d warnings\n", what.c_str(),
      sink.Tiles, static_cast<long long>(tiled->GetNumberOfOddColumns()),
      static_cast<long long>(dense->GetNumberOfOddColumns()), openWarnings);
    Expect(sink.Tiles == (70 + rows - 1) / rows && dense->GetNumberOfOddColumns() > 0 &&
        tiled->GetNumberOfOddColumns() == dense->GetNumberOfOddColumns(),
      what + "the dense update's odd columns");
    Expect(openWarnings == 1 &&
        message.find(std::to_string(tiled->GetNumberOfOddColumns()) + " of 3150 columns") !=
          std::string::npos,
      what + "one warning for the whole grid: " + message);
  }
}
}

int TestSlicemapExactTiles(int argc, char* argv[])
{
  vtkSmartPointer<vtkPolyData> bunny = SlicemapTest::ReadCGALMesh(argc, argv, "bunny00");
  if (!bunny)
  {
    return EXIT_FAILURE;
  }
  const char* modes[] = { "surface", "solid", "conservative" };
  const vtkSmartPointer<vtkPolyData> meshes[2] = { bunny, SlicemapTest::RandomUnion(7) };
  for (int m = 0; m < 2; ++m)
  {
    for (int mode = 0; mode < 3; ++mode)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        CompareTiles(meshes[m],
          std::string(m ? "union " : "bunny00 ") + modes[mode] + " axis " + std::to_string(axis),
          mode, axis, PARITY);
      }
    }
    CompareTiles(meshes[m], std::string(m ? "union" : "bunny00") + " solid nonzero",
      vtkSlicemapExactVoxelizer::SOLID, 1, vtkSlicemapExactVoxelizer::NONZERO);
  }
  const vtkSmartPointer<vtkPolyData> open = WithoutTop(bunny);
  // the winding rule's samples (near the hole) land in the right tiles
  for (int axis = 0; axis < 3; ++axis)
  {
    CompareTiles(open, "open bunny00 solid winding axis " + std::to_string(axis),
      vtkSlicemapExactVoxelizer::SOLID, axis, vtkSlicemapExactVoxelizer::WINDING);
  }
  CheckOpenMeshWarning(open);
  return SlicemapTest::Failures() ? EXIT_FAILURE : EXIT_SUCCESS;
}
