// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapGPUVoxelizer.h"

#include "vtkCommand.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkSlicemapShaders.h"
#include "vtkSlicemapTileSink.h"
#include "vtkSlicemapVoxelizeFS.h"
#include "vtkSlicemapVoxelizeGS.h"
#include "vtkSlicemapVoxelizeVS.h"
#include "vtkSlicemapWinding.h"
#include "vtkTextureUnitManager.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

using namespace vtkSlicemapRendering;

namespace
{
constexpr double ConservativeMargin = 1e-3; // box dilation, pixels and slices
constexpr float NoCrossing = 3.0e38f;       // range of a column no triangle crosses: (+big, -big)
constexpr double MaxTargetBytes = 1024.0 * 1024.0 * 1024.0; // GPU memory for render targets

// The shaders' variant (glsl/vtkSlicemapVoxelizeGS.glsl, vtkSlicemapVoxelizeFS.glsl).
std::string Variant(bool conservative, bool adaptive, bool ranges, bool nonzero = false)
{
  return std::string("#define CONSERVATIVE ") + (conservative ? "1" : "0") + "\n#define ADAPTIVE " +
    (adaptive ? "1" : "0") + "\n#define RANGES " + (ranges ? "1" : "0") + "\n#define NONZERO " +
    (nonzero ? "1" : "0") + "\n";
}

// The tiles of an nu x nv image whose targets take bytesPerPixel each, and
// of at most maximumTileWords words (0: any).
std::vector<Tile> OutputTiles(int nu, int nv, int tileSize, double bytesPerPixel,
  vtkIdType wordsPerColumn, vtkIdType maximumTileWords)
{
  double pixels = MaxTargetBytes / std::max(bytesPerPixel, 1.0);
  if (maximumTileWords > 0)
  {
    pixels = std::min(pixels, static_cast<double>(maximumTileWords) / wordsPerColumn);
  }
  return Tiles(nu, nv, tileSize, 1.0, std::max(pixels, 1.0));
}

// The part of `tile` inside the window `box` (u0, u1, v0, v1, ...), in the
// tile's coordinates; Width 0 when they do not meet.
Tile Overlap(const Tile& tile, const int box[6])
{
  const int x0 = std::max(tile.X, box[0]), x1 = std::min(tile.X + tile.Width - 1, box[1]);
  const int y0 = std::max(tile.Y, box[2]), y1 = std::min(tile.Y + tile.Height - 1, box[3]);
  if (x0 > x1 || y0 > y1)
  {
    return Tile{};
  }
  return { x0 - tile.X, y0 - tile.Y, x1 - x0 + 1, y1 - y0 + 1 };
}

// The tiles that meet the window `box`.
std::vector<Tile> TilesMeeting(const std::vector<Tile>& tiles, const int box[6])
{
  std::vector<Tile> meeting;
  std::copy_if(tiles.begin(), tiles.end(), std::back_inserter(meeting),
    [box](const Tile& tile) { return Overlap(tile, box).Width > 0; });
  return meeting;
}

// The passes holding slices first .. last, each with its targets up to
// `last` only; slice shifts unchanged, so every bit is drawn as in the whole.
std::vector<SlicePass> PassesMeeting(const std::vector<SlicePass>& passes, int first, int last)
{
  std::vector<SlicePass> meeting;
  for (SlicePass pass : passes)
  {
    if (pass.FirstSlice <= last && pass.FirstSlice + pass.Slices > first)
    {
      pass.Targets = std::min(pass.Targets, (last - pass.FirstSlice) / SlicesPerTarget + 1);
      meeting.push_back(pass);
    }
  }
  return meeting;
}

// A window inside an nu x nv image of ns-slice columns.
bool ValidWindow(const int box[6], int nu, int nv, int ns)
{
  const int sizes[3] = { nu, nv, ns };
  for (int a = 0; a < 3; ++a)
  {
    if (box[2 * a] < 0 || box[2 * a] > box[2 * a + 1] || box[2 * a + 1] >= sizes[a])
    {
      return false;
    }
  }
  return true;
}

const char* const ShaderFiles =
  "glsl/vtkSlicemapVoxelizeVS.glsl, vtkSlicemapVoxelizeGS.glsl, vtkSlicemapVoxelizeFS.glsl";
}

struct vtkSlicemapGPUVoxelizer::Internals
{
  // weak: a window that renders what this core voxelized must not be kept
  // alive by it (reference cycle through the pipeline)
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  GLuint VAO = 0;
  GLuint VBO = 0;
  GLuint IBO = 0;
  GLuint FBO = 0;
  GLuint Textures[MaxTargetsPerPass] = {};
  int TextureSize[2] = { 0, 0 };
  int NumberOfTextures = 0;
  // RG32F: 0 the column ranges read by the adaptive pass, 1 the range pass's target
  GLuint RangeTextures[2] = { 0, 0 };
  int RangeSize[2][2] = { { 0, 0 }, { 0, 0 } };
  std::vector<uint32_t> Readback;
  CrossingBuffer Crossings; // nonzero: the signed crossings of a draw
  std::vector<uint32_t> CrossingOrder;
  std::vector<float> TileRanges;
  std::vector<float> RangeReadback;

  void EnsureRangeTexture(int which, int width, int height)
  {
    if (this->RangeTextures[which] && width <= this->RangeSize[which][0] &&
      height <= this->RangeSize[which][1])
    {
      glBindTexture(GL_TEXTURE_2D, this->RangeTextures[which]);
      return;
    }
    if (!this->RangeTextures[which])
    {
      glGenTextures(1, &this->RangeTextures[which]);
    }
    width = std::max(width, this->RangeSize[which][0]);
    height = std::max(height, this->RangeSize[which][1]);
    glBindTexture(GL_TEXTURE_2D, this->RangeTextures[which]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, width, height, 0, GL_RG, GL_FLOAT, nullptr);
    this->RangeSize[which][0] = width;
    this->RangeSize[which][1] = height;
  }

  void Release()
  {
    if (this->VAO)
    {
      glDeleteVertexArrays(1, &this->VAO);
    }
    if (this->VBO)
    {
      glDeleteBuffers(1, &this->VBO);
    }
    if (this->IBO)
    {
      glDeleteBuffers(1, &this->IBO);
    }
    if (this->FBO)
    {
      glDeleteFramebuffers(1, &this->FBO);
    }
    this->ReleaseTextures();
    this->Crossings.Release();
    for (int which = 0; which < 2; ++which)
    {
      if (this->RangeTextures[which])
      {
        glDeleteTextures(1, &this->RangeTextures[which]);
      }
      this->RangeTextures[which] = 0;
      this->RangeSize[which][0] = this->RangeSize[which][1] = 0;
    }
    this->VAO = this->VBO = this->IBO = this->FBO = 0;
  }

  // The window died with its context, and the context with our objects:
  // forget their names.
  void Forget()
  {
    this->VAO = this->VBO = this->IBO = this->FBO = 0;
    this->Crossings.Forget();
    std::fill(this->Textures, this->Textures + MaxTargetsPerPass, 0);
    this->NumberOfTextures = 0;
    this->TextureSize[0] = this->TextureSize[1] = 0;
  }

  void ReleaseTextures()
  {
    if (this->NumberOfTextures)
    {
      glDeleteTextures(this->NumberOfTextures, this->Textures);
    }
    std::fill(this->Textures, this->Textures + MaxTargetsPerPass, 0);
    this->NumberOfTextures = 0;
    this->TextureSize[0] = this->TextureSize[1] = 0;
  }

  // Keep textures across calls; reallocate only when the tile grows or more
  // targets are needed.
  void EnsureTextures(int width, int height, int count)
  {
    if (width <= this->TextureSize[0] && height <= this->TextureSize[1] &&
      count <= this->NumberOfTextures)
    {
      return;
    }
    width = std::max(width, this->TextureSize[0]);
    height = std::max(height, this->TextureSize[1]);
    count = std::max(count, this->NumberOfTextures);
    this->ReleaseTextures();
    glGenTextures(count, this->Textures);
    for (int t = 0; t < count; ++t)
    {
      glBindTexture(GL_TEXTURE_2D, this->Textures[t]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexImage2D(
        GL_TEXTURE_2D, 0, GL_RGBA32UI, width, height, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    this->NumberOfTextures = count;
    this->TextureSize[0] = width;
    this->TextureSize[1] = height;
  }

  // Upload the triangles (column space) into the vertex and index buffers.
  void Upload(vtkShaderProgram* program, const float* points, vtkIdType numPoints,
    const unsigned int* triangles, vtkIdType numTriangles)
  {
    if (!this->VAO)
    {
      glGenVertexArrays(1, &this->VAO);
      glGenBuffers(1, &this->VBO);
      glGenBuffers(1, &this->IBO);
      glGenFramebuffers(1, &this->FBO);
    }
    vtkOpenGLClearErrorMacro();
    glBindVertexArray(this->VAO);
    glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
    glBufferData(GL_ARRAY_BUFFER, numPoints * 3 * sizeof(float), points, GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, this->IBO);
    glBufferData(
      GL_ELEMENT_ARRAY_BUFFER, numTriangles * 3 * sizeof(unsigned int), triangles, GL_STREAM_DRAW);
    GLint location = glGetAttribLocation(program->GetHandle(), "position");
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  }

  // Draw all triangles over one tile (its own origin in the textures).
  static void DrawTile(
    RenderTarget& target, vtkShaderProgram* program, const Tile& tile, vtkIdType numTriangles)
  {
    const float origin[2] = { static_cast<float>(tile.X), static_cast<float>(tile.Y) };
    const float size[2] = { static_cast<float>(tile.Width), static_cast<float>(tile.Height) };
    program->SetUniform2f("tileOrigin", origin);
    program->SetUniform2f("tileSize", size);
    target.DrawTriangles(tile.Width, tile.Height, 0, numTriangles * 3);
    glFinish();
  }

  // Draw all triangles over one tile appending their signed crossings to
  // the crossing buffer; the number of crossings (VTK_INT_MAX or more: too
  // many to count).
  vtkIdType DrawCrossings(
    RenderTarget& target, vtkShaderProgram* program, const Tile& tile, vtkIdType numTriangles)
  {
    // room for a few crossings a column; a draw that overflows is redrawn
    vtkIdType count = 4 * static_cast<vtkIdType>(tile.Width) * tile.Height;
    do
    {
      this->Crossings.Prepare(std::max<vtkIdType>(count, 1 << 12));
      program->SetUniformi(
        "capacity", static_cast<int>(std::min<vtkIdType>(this->Crossings.Capacity(), VTK_INT_MAX)));
      DrawTile(target, program, tile, numTriangles);
      count = this->Crossings.Count();
    } while (count > this->Crossings.Capacity() && count < VTK_INT_MAX);
    return count;
  }

  // One pass of slices over one tile into the slicemap targets, drawn in its
  // `part` only (tile coordinates).
  bool DrawPass(RenderTarget& target, vtkShaderProgram* program, const Tile& tile, const Tile& part,
    const SlicePass& pass, vtkIdType numTriangles, std::string& error)
  {
    if (!target.Attach(this->Textures, pass.Targets, error))
    {
      return false;
    }
    target.Restrict(part.X, part.Y, part.Width, part.Height);
    target.Clear();
    program->SetUniformf("sliceShift", static_cast<float>(pass.FirstSlice));
    program->SetUniformi("passSlices", pass.Slices);
    DrawTile(target, program, tile, numTriangles);
    return true;
  }

  // Read the `part` of the tile (tile coordinates) of each target of the pass
  // back and scatter its 4 channels (32 slices each) into word planes of rows
  // of `rowLength` words, where the tile lies at `destination`.
  void ReadPass(RenderTarget& target, const Tile& part, const Tile& destination,
    const SlicePass& pass, vtkIdType rowLength, vtkIdType planeSize, vtkIdType wordsPerColumn,
    uint32_t* planes)
  {
    this->Readback.resize(static_cast<size_t>(part.Width) * part.Height * 4);
    for (int t = 0; t < pass.Targets; ++t)
    {
      target.Read(t, part.X, part.Y, part.Width, part.Height, GL_RGBA_INTEGER, GL_UNSIGNED_INT,
        this->Readback.data());
      for (int c = 0; c < 4; ++c)
      {
        const vtkIdType word = pass.FirstSlice / 32 + t * 4 + c;
        if (word >= wordsPerColumn)
        {
          break;
        }
        uint32_t* plane = planes + word * planeSize;
        const uint32_t* src = this->Readback.data() + c;
        for (int y = 0; y < part.Height; ++y)
        {
          uint32_t* dst = plane + static_cast<vtkIdType>(destination.Y + part.Y + y) * rowLength +
            destination.X + part.X;
          const uint32_t* row = src + static_cast<size_t>(y) * part.Width * 4;
          for (int x = 0; x < part.Width; ++x)
          {
            dst[x] = row[4 * x];
          }
        }
      }
    }
  }

  // The tile's part of the columns' (near, far) ranges, into the texture
  // the adaptive pass reads (bound on the active unit).
  void UploadTileRanges(const float* ranges, int nu, const Tile& tile)
  {
    this->TileRanges.resize(static_cast<size_t>(tile.Width) * tile.Height * 2);
    for (int y = 0; y < tile.Height; ++y)
    {
      const float* row = ranges + 2 * (static_cast<vtkIdType>(tile.Y + y) * nu + tile.X);
      std::copy(row, row + 2 * tile.Width,
        this->TileRanges.data() + static_cast<size_t>(y) * tile.Width * 2);
    }
    glTexSubImage2D(
      GL_TEXTURE_2D, 0, 0, 0, tile.Width, tile.Height, GL_RG, GL_FLOAT, this->TileRanges.data());
  }

  // Read the depth-range target of one tile into the ranges of the image
  // (the target holds (near, -far)).
  void ReadRanges(RenderTarget& target, const Tile& tile, int nu, float* ranges)
  {
    this->RangeReadback.resize(static_cast<size_t>(tile.Width) * tile.Height * 2);
    target.Read(0, 0, 0, tile.Width, tile.Height, GL_RG, GL_FLOAT, this->RangeReadback.data());
    for (int y = 0; y < tile.Height; ++y)
    {
      float* dst = ranges + 2 * (static_cast<vtkIdType>(tile.Y + y) * nu + tile.X);
      const float* src = this->RangeReadback.data() + static_cast<size_t>(y) * tile.Width * 2;
      for (int x = 0; x < tile.Width; ++x)
      {
        dst[2 * x] = src[2 * x];
        dst[2 * x + 1] = -src[2 * x + 1];
      }
    }
  }
};

vtkStandardNewMacro(vtkSlicemapGPUVoxelizer);

std::recursive_mutex& vtkSlicemapGPUVoxelizer::GetGraphicsMutex()
{
  static std::recursive_mutex mutex;
  return mutex;
}

vtkSlicemapGPUVoxelizer::vtkSlicemapGPUVoxelizer()
  : Internal(new Internals)
{
}

vtkSlicemapGPUVoxelizer::~vtkSlicemapGPUVoxelizer()
{
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
}

void vtkSlicemapGPUVoxelizer::SetRenderWindow(vtkRenderWindow* window)
{
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (window && !glWindow)
  {
    vtkErrorMacro(
      "The render window must be a vtkOpenGLRenderWindow, not a " << window->GetClassName() << ".");
    return;
  }
  if (glWindow && glWindow == this->Internal->Window)
  {
    return;
  }
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  if (this->Internal->Window)
  {
    this->ReleaseGraphicsResources(this->Internal->Window);
  }
  this->Internal->Forget(); // released, or gone with a destroyed window
  this->Internal->Window = glWindow;
  this->Modified();
}

vtkRenderWindow* vtkSlicemapGPUVoxelizer::GetRenderWindow()
{
  return this->Internal->Window;
}

void vtkSlicemapGPUVoxelizer::ReleaseGraphicsResources(vtkWindow* window)
{
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWindow || glWindow != this->Internal->Window || !this->Internal->VAO)
  {
    return;
  }
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  glWindow->MakeCurrent();
  if (glWindow->IsCurrent())
  {
    this->Internal->Release();
  }
}

bool vtkSlicemapGPUVoxelizer::MakeCurrent()
{
  vtkOpenGLRenderWindow* win = this->Internal->Window;
  win->Initialize(); // creates the context if the window has none yet
  win->MakeCurrent();
  if (!win->IsCurrent())
  {
    vtkErrorMacro("Could not make an OpenGL context current on "
      << win->GetClassName() << " (is it current in another thread?).");
    return false;
  }
  int major = 0, minor = 0;
  win->GetOpenGLVersion(major, minor);
  if (major * 10 + minor < 33)
  {
    vtkErrorMacro("The slicemap needs OpenGL 3.3 (integer render targets and logic ops); "
      << "this context offers " << major << "." << minor << ".");
    return false;
  }
  return true;
}

struct vtkSlicemapGPUVoxelizer::RenderRequest
{
  const float* Points; // xyz triples, column space
  vtkIdType NumberOfPoints;
  const unsigned int* Triangles; // 3 point indices a triangle
  vtkIdType NumberOfTriangles;
  int Dimensions[3]; // nu, nv, ns
  int Mode;
  const float* Ranges; // adaptive grid: each column's (near, far); null: uniform
};

struct vtkSlicemapGPUVoxelizer::DrawSetup
{
  vtkShaderProgram* Program = nullptr; // bound, the geometry uploaded
  int TileSize = 0;                    // largest tile side
  int TargetsPerPass = 0;
};

// The tiles (and, but for the winding draws, the slice passes) that meet the
// output's box, cut from the whole image's tiling so that every bit is drawn
// as without a window.
struct vtkSlicemapGPUVoxelizer::PassPlan
{
  vtkShaderProgram* Program;
  RenderTarget& Target;
  std::vector<Tile> Tiles;
  std::vector<SlicePass> Passes;
};

bool vtkSlicemapGPUVoxelizer::Prepare(
  const RenderRequest& request, const std::string& variant, DrawSetup& setup)
{
  Internals& in = *this->Internal;
  const double t0 = vtkTimerLog::GetUniversalTime();
  if (!this->MakeCurrent())
  {
    return false;
  }
  const TargetLimits limits = QueryTargetLimits();
  this->MaximumTileSize = limits.MaximumTileSize;
  setup.TileSize = this->MaximumTileSize;
  if (this->TileSizeLimit > 0)
  {
    setup.TileSize = std::min(setup.TileSize, this->TileSizeLimit);
  }
  setup.TargetsPerPass = limits.TargetsPerPass;
  if (setup.TileSize <= 0 || setup.TargetsPerPass <= 0)
  {
    vtkErrorMacro("The OpenGL context reports no usable render targets.");
    return false;
  }
  std::string error;
  setup.Program = ReadyProgram(in.Window, ShaderSource(vtkSlicemapVoxelizeVS),
    ShaderSource(vtkSlicemapVoxelizeGS, variant), ShaderSource(vtkSlicemapVoxelizeFS, variant),
    ShaderFiles, error);
  if (!setup.Program)
  {
    vtkErrorMacro("Could not voxelize: " << error << ".");
    return false;
  }
  const double t1 = vtkTimerLog::GetUniversalTime();
  this->ContextSeconds = t1 - t0;
  in.Upload(setup.Program, request.Points, request.NumberOfPoints, request.Triangles,
    request.NumberOfTriangles);
  this->UploadSeconds = vtkTimerLog::GetUniversalTime() - t1;
  return true;
}

// Where the words of a finished tile go: into the planes of the window's
// columns (the whole image without one), or, with a sink, into a buffer of the
// tile alone that the sink then takes (so that only one tile's words exist at
// a time; a sink gets the whole image, tiles never cut by a window).
struct vtkSlicemapGPUVoxelizer::TileOutput
{
  uint32_t* Planes = nullptr;
  const int* Window = nullptr;          // u0, u1, v0, v1, s0, s1 of Voxelize(), or none
  int Box[6] = { 0, -1, 0, -1, 0, -1 }; // the columns and slices computed
  vtkIdType RowLength = 0;              // of the planes written
  vtkIdType PlaneSize = 0;
  vtkIdType WordsPerColumn = 0;
  int Slices = 0;
  vtkSlicemapTileSink* Sink = nullptr;
  std::vector<uint32_t> Buffer;

  vtkIdType TileWordLimit() const { return this->Sink ? this->Sink->MaximumTileWords : 0; }

  // The columns' slice count and the box computed; the planes start zeroed.
  void Start(int ns, const int box[6])
  {
    std::copy(box, box + 6, this->Box);
    this->WordsPerColumn = (ns + 31) / 32;
    this->Slices = ns;
    this->RowLength = box[1] - box[0] + 1;
    this->PlaneSize = this->RowLength * (box[3] - box[2] + 1);
    if (this->Planes)
    {
      std::fill(this->Planes, this->Planes + this->WordsPerColumn * this->PlaneSize, 0u);
    }
  }

  // Where the tile's origin lies in the planes to write (at its place in the
  // box's columns, or at the origin of a zeroed buffer of its own).
  Tile Begin(const Tile& tile, uint32_t*& planes)
  {
    if (!this->Sink)
    {
      planes = this->Planes;
      return Tile{ tile.X - this->Box[0], tile.Y - this->Box[2], tile.Width, tile.Height };
    }
    this->RowLength = tile.Width;
    this->PlaneSize = static_cast<vtkIdType>(tile.Width) * tile.Height;
    this->Buffer.assign(static_cast<size_t>(this->PlaneSize * this->WordsPerColumn), 0u);
    planes = this->Buffer.data();
    return Tile{ 0, 0, tile.Width, tile.Height };
  }

  // Hand a tile's buffer to the sink, the bits past the last slice cleared
  // (solid mode flips them too).
  bool Finish(const Tile& tile, std::string& error)
  {
    if (!this->Sink)
    {
      return true;
    }
    if (this->Slices % 32 != 0)
    {
      const uint32_t keep = (1u << (this->Slices % 32)) - 1u;
      uint32_t* top = this->Buffer.data() + (this->WordsPerColumn - 1) * this->PlaneSize;
      for (vtkIdType i = 0; i < this->PlaneSize; ++i)
      {
        top[i] &= keep;
      }
    }
    return this->Sink->AddTile(tile.X, tile.Y, tile.Width, tile.Height, this->Buffer.data(), error);
  }
};

bool vtkSlicemapGPUVoxelizer::Voxelize(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  uint32_t* planes, const int window[6])
{
  TileOutput output;
  output.Planes = planes;
  output.Window = window;
  return this->Render(
    { points, numPoints, triangles, numTriangles, { nu, nv, ns }, mode, nullptr }, output);
}

bool vtkSlicemapGPUVoxelizer::VoxelizeTiles(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  vtkSlicemapTileSink* sink)
{
  if (!sink)
  {
    vtkErrorMacro("VoxelizeTiles needs a tile sink.");
    return false;
  }
  TileOutput output;
  output.Sink = sink;
  return this->Render(
    { points, numPoints, triangles, numTriangles, { nu, nv, ns }, mode, nullptr }, output);
}

bool vtkSlicemapGPUVoxelizer::Progress(double done)
{
  this->InvokeEvent(vtkCommand::ProgressEvent, &done);
  return !this->AbortExecute;
}

bool vtkSlicemapGPUVoxelizer::VoxelizeAdaptive(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  const float* ranges, uint32_t* planes)
{
  if (mode != SURFACE && mode != SOLID)
  {
    vtkErrorMacro(
      "The adaptive slicemap supports surface and solid mode, not mode " << mode << ".");
    return false;
  }
  if (!ranges)
  {
    vtkErrorMacro("VoxelizeAdaptive needs the columns' depth ranges.");
    return false;
  }
  TileOutput output;
  output.Planes = planes;
  return this->Render(
    { points, numPoints, triangles, numTriangles, { nu, nv, ns }, mode, ranges }, output);
}

bool vtkSlicemapGPUVoxelizer::StartWork()
{
  this->ContextSeconds = this->UploadSeconds = this->RenderSeconds = this->ReadbackSeconds = 0;
  this->AbortExecute = 0;
  if (!this->Internal->Window)
  {
    this->Internal->Forget();
    vtkErrorMacro("No render window (none was set, or it was destroyed): call SetRenderWindow().");
    return false;
  }
  return true;
}

bool vtkSlicemapGPUVoxelizer::ComputeColumnRanges(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, float* ranges)
{
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  Internals& in = *this->Internal;
  if (!this->StartWork())
  {
    return false;
  }
  if (nu <= 0 || nv <= 0)
  {
    vtkErrorMacro("Image sizes must be positive, got " << nu << " x " << nv << ".");
    return false;
  }
  const vtkIdType planeSize = static_cast<vtkIdType>(nu) * nv;
  for (vtkIdType i = 0; i < planeSize; ++i)
  {
    ranges[2 * i] = NoCrossing;
    ranges[2 * i + 1] = -NoCrossing;
  }
  // no slices: the range pass has the surface pass's coverage
  const RenderRequest request{ points, numPoints, triangles, numTriangles, { nu, nv, 0 }, SURFACE,
    nullptr };
  DrawSetup setup;
  if (numTriangles == 0 || !this->Prepare(request, Variant(false, false, true), setup))
  {
    return numTriangles == 0;
  }
  RenderTarget target(in.Window, in.FBO, Combine::Min);
  const std::vector<Tile> tiles = Tiles(nu, nv, setup.TileSize, 8.0, MaxTargetBytes);
  in.EnsureRangeTexture(1, tiles[0].Width, tiles[0].Height);
  glBindTexture(GL_TEXTURE_2D, 0);
  std::string error;
  bool ok = target.Attach(&in.RangeTextures[1], 1, error);
  for (size_t i = 0; i < tiles.size() && ok; ++i)
  {
    const double r0 = vtkTimerLog::GetUniversalTime();
    const float far[4] = { NoCrossing, NoCrossing, 0.0f, 0.0f };
    target.Clear(far);
    Internals::DrawTile(target, setup.Program, tiles[i], numTriangles);
    const double r1 = vtkTimerLog::GetUniversalTime();
    this->RenderSeconds += r1 - r0;
    in.ReadRanges(target, tiles[i], nu, ranges);
    this->ReadbackSeconds += vtkTimerLog::GetUniversalTime() - r1;
    ok = RenderTarget::CheckError("computing depth ranges", error);
  }
  if (!ok)
  {
    vtkErrorMacro("Could not compute the columns' depth ranges: " << error << ".");
  }
  return ok;
}

void vtkSlicemapGPUVoxelizer::SetModeUniforms(
  vtkShaderProgram* program, const RenderRequest& request)
{
  if (request.Mode == CONSERVATIVE)
  {
    // float rounding of column coordinates grows with the grid's size
    const int* d = request.Dimensions;
    const double largest = std::max({ d[0], d[1], d[2] });
    program->SetUniformf("eps", static_cast<float>(ConservativeMargin + 8.0 * largest * 0x1p-24));
  }
  else
  {
    program->SetUniformi("solid", request.Mode == SOLID ? 1 : 0);
  }
}

bool vtkSlicemapGPUVoxelizer::Render(const RenderRequest& request, TileOutput& output)
{
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  const int* d = request.Dimensions;
  if (!this->StartWork() || !this->StartOutput(d[0], d[1], d[2], output))
  {
    return false;
  }
  const bool nonzero = request.Mode == SOLID && this->FillRule == NONZERO;
  const std::string variant =
    Variant(request.Mode == CONSERVATIVE, request.Ranges != nullptr, false, nonzero);
  DrawSetup setup;
  if (request.NumberOfTriangles == 0 || (nonzero && !this->CheckWindingSupport()) ||
    !this->Prepare(request, variant, setup))
  {
    return request.NumberOfTriangles == 0; // a sink gets no tile: every column is empty
  }
  return nonzero ? this->RenderWinding(request, setup, output)
                 : this->RenderPasses(request, setup, output);
}

bool vtkSlicemapGPUVoxelizer::RenderPasses(
  const RenderRequest& request, const DrawSetup& setup, TileOutput& output)
{
  Internals& in = *this->Internal;
  const int* d = request.Dimensions;
  this->SetModeUniforms(setup.Program, request);
  const std::vector<SlicePass> allPasses = SlicePasses(d[2], setup.TargetsPerPass);
  // Keep the render targets within MaxTargetBytes (and a sink's tiles within
  // its words): smaller tiles, more of them.
  const std::vector<Tile> allTiles = OutputTiles(d[0], d[1], setup.TileSize,
    16.0 * allPasses[0].Targets, output.WordsPerColumn, output.TileWordLimit());
  in.EnsureTextures(allTiles[0].Width, allTiles[0].Height, allPasses[0].Targets);
  const bool adaptive = request.Ranges != nullptr;
  ScopedTextureUnit rangeUnit(adaptive ? in.Window.Get() : nullptr);
  if (adaptive &&
    !this->BindColumnRanges(
      setup.Program, rangeUnit.Unit, allTiles[0].Width, allTiles[0].Height, d[2]))
  {
    return false;
  }
  RenderTarget target(in.Window, in.FBO, request.Mode == SOLID ? Combine::Xor : Combine::Or);
  const int* box = output.Box;
  const PassPlan plan{ setup.Program, target, TilesMeeting(allTiles, box),
    PassesMeeting(allPasses, box[4], box[5]) };
  std::string error;
  bool ok = true;
  for (size_t i = 0; i < plan.Tiles.size() && ok; ++i)
  {
    ok = this->RenderTile(request, plan, i, output, error);
  }
  if (!ok && !this->AbortExecute)
  {
    vtkErrorMacro("Could not voxelize: " << error << ".");
  }
  return ok;
}

bool vtkSlicemapGPUVoxelizer::RenderTile(const RenderRequest& request, const PassPlan& plan,
  size_t tileIndex, TileOutput& output, std::string& error)
{
  Internals& in = *this->Internal;
  const Tile& tile = plan.Tiles[tileIndex];
  const Tile part = Overlap(tile, output.Box); // the window's part of the tile
  if (request.Ranges)
  {
    in.UploadTileRanges(request.Ranges, request.Dimensions[0], tile);
  }
  uint32_t* planes = nullptr;
  const Tile destination = output.Begin(tile, planes);
  const double steps = static_cast<double>(plan.Tiles.size() * plan.Passes.size());
  for (size_t p = 0; p < plan.Passes.size(); ++p)
  {
    const SlicePass& pass = plan.Passes[p];
    const double r0 = vtkTimerLog::GetUniversalTime();
    const bool drawn =
      in.DrawPass(plan.Target, plan.Program, tile, part, pass, request.NumberOfTriangles, error);
    const double r1 = vtkTimerLog::GetUniversalTime();
    this->RenderSeconds += r1 - r0;
    if (!drawn)
    {
      return false;
    }
    in.ReadPass(plan.Target, part, destination, pass, output.RowLength, output.PlaneSize,
      output.WordsPerColumn, planes);
    this->ReadbackSeconds += vtkTimerLog::GetUniversalTime() - r1;
    if (!RenderTarget::CheckError("voxelizing", error) ||
      !this->Progress((tileIndex * plan.Passes.size() + p + 1) / steps))
    {
      return false;
    }
  }
  return output.Finish(tile, error);
}

double vtkSlicemapGPUVoxelizer::GetTileBytes(int nu, int nv, int ns, vtkIdType maximumTileWords)
{
  // as Render() tiles, with MaxTargetsPerPass targets (the most a pass attaches)
  const vtkIdType wordsPerColumn = (ns + 31) / 32;
  const int targets = std::min(MaxTargetsPerPass, (ns + SlicesPerTarget - 1) / SlicesPerTarget);
  const Tile tile =
    OutputTiles(nu, nv, std::max(nu, nv), 16.0 * targets, wordsPerColumn, maximumTileWords).front();
  // the tile's words, its targets (16 bytes a pixel each) and one target's readback
  return static_cast<double>(tile.Width) * tile.Height *
    (4.0 * wordsPerColumn + 16.0 * targets + 16.0);
}

bool vtkSlicemapGPUVoxelizer::StartOutput(int nu, int nv, int ns, TileOutput& output)
{
  const int whole[6] = { 0, nu - 1, 0, nv - 1, 0, ns - 1 };
  const int* box = output.Window ? output.Window : whole;
  if (nu > 0 && nv > 0 && ns > 0 && ValidWindow(box, nu, nv, ns))
  {
    output.Start(ns, box);
    return true;
  }
  vtkErrorMacro("Grid sizes must be positive and the window inside the grid, got "
    << nu << " x " << nv << " x " << ns << ", window (" << box[0] << ".." << box[1] << ", "
    << box[2] << ".." << box[3] << ", " << box[4] << ".." << box[5] << ").");
  return false;
}

void vtkSlicemapGPUVoxelizer::SetBoundaryWinding(
  const vtkSlicemapBoundaryWinding* boundary, int axis)
{
  this->BoundaryWinding = boundary;
  this->BoundaryAxis = axis;
}

bool vtkSlicemapGPUVoxelizer::CheckWindingSupport()
{
  if (!this->MakeCurrent())
  {
    return false;
  }
  int major = 0, minor = 0;
  this->Internal->Window->GetOpenGLVersion(major, minor);
  if (major * 10 + minor < 43)
  {
    vtkErrorMacro("The nonzero fill rule needs OpenGL 4.3 (shader storage buffers); this "
      << "context offers " << major << "." << minor << ": use the parity fill rule.");
    return false;
  }
  return true;
}

bool vtkSlicemapGPUVoxelizer::RenderWinding(
  const RenderRequest& request, const DrawSetup& setup, TileOutput& output)
{
  Internals& in = *this->Internal;
  const int* d = request.Dimensions;
  RenderTarget target(in.Window, in.FBO, Combine::Replace);
  setup.Program->SetUniformi("solid", 1);
  setup.Program->SetUniformf("sliceShift", 0.0f);
  setup.Program->SetUniformi("passSlices", d[2]);
  const std::vector<Tile> allTiles =
    OutputTiles(d[0], d[1], setup.TileSize, 0.0, output.WordsPerColumn, output.TileWordLimit());
  ScopedTextureUnit rangeUnit(request.Ranges ? in.Window.Get() : nullptr);
  if (request.Ranges &&
    !this->BindColumnRanges(
      setup.Program, rangeUnit.Unit, allTiles[0].Width, allTiles[0].Height, d[2]))
  {
    return false;
  }
  // the window's columns: whole columns (every crossing counts), its tiles only
  const PassPlan plan{ setup.Program, target, TilesMeeting(allTiles, output.Box), {} };
  std::string error;
  bool ok = target.AttachNone(allTiles[0].Width, allTiles[0].Height, error);
  for (size_t i = 0; i < plan.Tiles.size() && ok; ++i)
  {
    ok = this->RenderWindingTile(request, plan, i, output, error);
  }
  in.Crossings.Unbind();
  if (!ok && !this->AbortExecute)
  {
    vtkErrorMacro("Could not voxelize with the nonzero rule: "
      << (error.empty() ? "the crossing buffer could not be read" : error) << ".");
  }
  return ok;
}

bool vtkSlicemapGPUVoxelizer::RenderWindingTile(const RenderRequest& request, const PassPlan& plan,
  size_t tileIndex, TileOutput& output, std::string& error)
{
  Internals& in = *this->Internal;
  const Tile& tile = plan.Tiles[tileIndex];
  if (request.Ranges)
  {
    in.UploadTileRanges(request.Ranges, request.Dimensions[0], tile);
  }
  const Tile part = Overlap(tile, output.Box);
  plan.Target.Restrict(part.X, part.Y, part.Width, part.Height);
  const double r0 = vtkTimerLog::GetUniversalTime();
  const vtkIdType count =
    in.DrawCrossings(plan.Target, plan.Program, tile, request.NumberOfTriangles);
  const double r1 = vtkTimerLog::GetUniversalTime();
  this->RenderSeconds += r1 - r0;
  const uint32_t* crossings = in.Crossings.Map(count);
  bool ok = crossings != nullptr && count < VTK_INT_MAX;
  if (ok)
  {
    uint32_t* planes = nullptr;
    const Tile destination = output.Begin(tile, planes);
    AddWindingBits(crossings, count, tile, destination, output.RowLength, request.Dimensions[2],
      output.PlaneSize, in.CrossingOrder, planes, this->BoundaryWinding, this->BoundaryAxis);
  }
  in.Crossings.Unmap();
  ok = ok && output.Finish(tile, error);
  this->ReadbackSeconds += vtkTimerLog::GetUniversalTime() - r1;
  ok = ok && RenderTarget::CheckError("summing signed crossings", error);
  return ok && this->Progress((tileIndex + 1.0) / plan.Tiles.size());
}

bool vtkSlicemapGPUVoxelizer::BindColumnRanges(
  vtkShaderProgram* program, int unit, int tileWidth, int tileHeight, int ns)
{
  if (unit < 0)
  {
    vtkErrorMacro("No free texture unit for the column depth ranges.");
    return false;
  }
  Internals& in = *this->Internal;
  in.EnsureRangeTexture(0, tileWidth, tileHeight);
  BindColumnRangeTexture(in.Window, program, unit, in.RangeTextures[0], ns);
  return true;
}

void vtkSlicemapGPUVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->Internal->Window.Get() << "\n";
  os << indent << "TileSizeLimit: " << this->TileSizeLimit << "\n";
  os << indent << "FillRule: " << (this->FillRule == NONZERO ? "NonZero" : "Parity") << "\n";
  os << indent << "BoundaryWinding: " << static_cast<const void*>(this->BoundaryWinding) << "\n";
  os << indent << "AbortExecute: " << this->AbortExecute << "\n";
  os << indent << "MaximumTileSize: " << this->MaximumTileSize << "\n";
  os << indent << "ContextSeconds: " << this->ContextSeconds << "\n";
  os << indent << "UploadSeconds: " << this->UploadSeconds << "\n";
  os << indent << "RenderSeconds: " << this->RenderSeconds << "\n";
  os << indent << "ReadbackSeconds: " << this->ReadbackSeconds << "\n";
}

const char* vtkSlicemapGPUVoxelizer::GetGeometryShaderSource()
{
  static const std::string source =
    ShaderSource(vtkSlicemapVoxelizeGS, Variant(false, false, false));
  return source.c_str();
}

const char* vtkSlicemapGPUVoxelizer::GetFragmentShaderSource()
{
  static const std::string source =
    ShaderSource(vtkSlicemapVoxelizeFS, Variant(false, false, false));
  return source.c_str();
}

const char* vtkSlicemapGPUVoxelizer::GetRangesFragmentShaderSource()
{
  static const std::string source =
    ShaderSource(vtkSlicemapVoxelizeFS, Variant(false, false, true));
  return source.c_str();
}

const char* vtkSlicemapGPUVoxelizer::GetFittedFragmentShaderSource()
{
  static const std::string source =
    ShaderSource(vtkSlicemapVoxelizeFS, Variant(false, true, false) + "#define FAR_NEGATED 1\n");
  return source.c_str();
}
