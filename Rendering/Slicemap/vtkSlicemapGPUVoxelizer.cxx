#include "vtkSlicemapGPUVoxelizer.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkSlicemapRenderingInternals.h"
#include "vtkSmartPointer.h"
#include "vtkTextureUnitManager.h"
#include "vtkTimerLog.h"
#include "vtkWeakPointer.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace
{
constexpr int MaxTargets = 8;         // GL_RGBA32UI render targets a pass can use
constexpr int SlicesPerTarget = 128;  // 4 channels x 32 bits
constexpr double ConservativeMargin = 1e-3; // box dilation, pixels and slices
constexpr float NoCrossing = 3.0e38f; // range of a column no triangle crosses: (+big, -big)
constexpr double MaxTargetBytes = 1024.0 * 1024.0 * 1024.0; // GPU memory for render targets

// Both geometry shaders draw the bounding rectangle of pixels first .. last
// (none when empty) as the corners of a triangle strip, each vertex carrying
// the whole triangle (p0, p1, p2) for the fragment shader.
const char* const TileRectangle = R"(  if (any(greaterThan(first, last)))
  {
    return;
  }
  vec2 lo = first, hi = last + 1.0;
  vec2 ndcLo = lo / tileSize * 2.0 - 1.0, ndcHi = hi / tileSize * 2.0 - 1.0;
  vec2 corners[4] = vec2[4](ndcLo, vec2(ndcHi.x, ndcLo.y), vec2(ndcLo.x, ndcHi.y), ndcHi);)";

// The end of a geometry shader's main(): emit corners[0 .. count - 1].
std::string EmitCorners(const std::string& count)
{
  return "  for (int i = 0; i < " + count + R"(; ++i)
  {
    p0 = a;
    p1 = b;
    p2 = c;
    gl_Position = vec4(corners[i], 0.0, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
)";
}

// The rasterizer would snap vertices (llvmpipe to 1/256 pixel) and so miss or
// add columns near edges, where steep triangles move the crossing by whole
// slices. Instead each triangle is drawn as its pixel bounding box and the
// fragment shader decides coverage exactly as the CGAL reference does: edge
// functions from the unsnapped vertices, each edge evaluated in one canonical
// direction so that neighbours agree bit for bit, and points on an edge moved
// symbolically by (e, e^2). Depth is the triangle's plane at the pixel center.
const char* VertexShader = R"(#version 330 core
in vec3 position;
uniform vec2 tileOrigin; // lower-left pixel of this tile
out vec3 tilePosition;
void main()
{
  tilePosition = vec3(position.xy - tileOrigin, position.z);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
)";

const std::string GeometryShader = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
in vec3 tilePosition[];
uniform vec2 tileSize;
flat out vec3 p0;
flat out vec3 p1;
flat out vec3 p2;
void main()
{
  vec3 a = tilePosition[0], b = tilePosition[1], c = tilePosition[2];
  if (cross(b - a, c - a).z == 0.0)
  {
    return; // parallel to the columns (or degenerate): no crossing
  }
  // the pixels whose centers (i + 0.5) lie in the triangle's bounding box;
  // most triangles of a dense mesh contain none and stop here
  vec2 first = max(ceil(min(min(a.xy, b.xy), c.xy) - 0.5), vec2(0.0));
  vec2 last = min(floor(max(max(a.xy, b.xy), c.xy) - 0.5), tileSize - 1.0);
)" + std::string(TileRectangle) + "\n" + EmitCorners("4");

// The MaxTargets mask outputs of the voxelizing fragment shaders (one
// GL_RGBA32UI render target each); both programs declare and write them alike.
const char* const MaskOutputs = R"(layout(location = 0) out uvec4 mask0;
layout(location = 1) out uvec4 mask1;
layout(location = 2) out uvec4 mask2;
layout(location = 3) out uvec4 mask3;
layout(location = 4) out uvec4 mask4;
layout(location = 5) out uvec4 mask5;
layout(location = 6) out uvec4 mask6;
layout(location = 7) out uvec4 mask7;
)";

// "maskT = target(args, T);" for every output T
std::string MaskWrites(const std::string& args)
{
  std::string writes;
  for (int t = 0; t < MaxTargets; ++t)
  {
    const std::string index = std::to_string(t);
    writes += "  mask" + index + " = target(" + args + ", " + index + ");\n";
  }
  return writes;
}

// Each fragment writes a 1024-bit mask; the framebuffer's logic op (OR for
// surface, XOR for solid) combines the masks of all fragments of a column.
// One body, three programs (see FragmentSource): the uniform slicemap, the
// adaptive one (ADAPTIVE: each column's slices spread between its own near
// and far depth, read from the columnRanges texture) and the per-column
// depth range pass (RANGES: writes (depth, -depth), blended with GL_MIN).
const std::string FragmentShaderBody = R"(
flat in vec3 p0;
flat in vec3 p1;
flat in vec3 p2;
#if RANGES
layout(location = 0) out vec2 range;
#else
uniform float sliceShift; // first slice of this pass
uniform int solid;
uniform int passSlices;
)" + std::string(MaskOutputs) + R"(#endif
#if ADAPTIVE
uniform sampler2D columnRanges; // near, far of each pixel of the tile (column space)
uniform float totalSlices;
#endif

#if !RANGES
uint word(int first, int lo)
{
  int local = first - lo;
  if (solid != 0)
  {
    // every slice from 'first' on
    if (local <= 0) return 0xFFFFFFFFu;
    if (local >= 32) return 0u;
    return 0xFFFFFFFFu << uint(local);
  }
  if (local < 0 || local >= 32) return 0u;
  return 1u << uint(local);
}

uvec4 target(int first, int t)
{
  int lo = t * 128;
  return uvec4(word(first, lo), word(first, lo + 32), word(first, lo + 64), word(first, lo + 96));
}
#endif

// Side of the point on the edge from 'from' to 'to': +1 or -1, never 0.
// The value is computed along the edge's canonical (lexicographic) direction,
// so the two triangles sharing an edge get exactly opposite answers.
float side(vec2 from, vec2 to, vec2 p)
{
  bool flip = to.x < from.x || (to.x == from.x && to.y < from.y);
  vec2 a = flip ? to : from;
  vec2 b = flip ? from : to;
  vec2 e = b - a;
  float s = e.x * (p.y - a.y) - e.y * (p.x - a.x);
  if (s == 0.0)
  {
    s = (e.y != 0.0) ? -e.y : e.x; // the point moved by (eps, eps^2)
  }
  return flip ? -sign(s) : sign(s);
}

void main()
{
  vec2 p = gl_FragCoord.xy; // the column through this pixel center
  float s0 = side(p0.xy, p1.xy, p);
  float s1 = side(p1.xy, p2.xy, p);
  float s2 = side(p2.xy, p0.xy, p);
  if (s0 == 0.0 || s0 != s1 || s1 != s2)
  {
    discard;
  }
  vec3 n = cross(p1 - p0, p2 - p0);
  vec2 d = p - p0.xy;
  float depth = p0.z - (n.x * d.x + n.y * d.y) / n.z;
#if RANGES
  range = vec2(depth, -depth);
#else
#if ADAPTIVE
  // slice k of this column covers near + [k, k + 1) * (far - near) / totalSlices;
  // every crossing lies in [near, far], the far one in the last slice
  vec2 r = texelFetch(columnRanges, ivec2(gl_FragCoord.xy), 0).xy;
  float len = r.y - r.x;
  float g = len > 0.0 ? (depth - r.x) / len * totalSlices : 0.0;
  float f = ((solid != 0) ? floor(g + 0.5) : clamp(floor(g), 0.0, totalSlices - 1.0)) - sliceShift;
#else
  float sliceCoord = depth - sliceShift;
  // surface: the slice containing the crossing, [k, k+1);
  // solid: the first slice whose center k + 0.5 lies beyond the crossing.
  float f = (solid != 0) ? floor(sliceCoord + 0.5) : floor(sliceCoord);
#endif
  if (f >= float(passSlices) || (solid == 0 && f < 0.0))
  {
    discard;
  }
  int first = int(max(f, 0.0));
)" + MaskWrites("first") + R"(#endif
}
)";

std::string FragmentSource(bool adaptive, bool ranges)
{
  return std::string("#version 330 core\n#define ADAPTIVE ") + (adaptive ? "1" : "0") +
    "\n#define RANGES " + (ranges ? "1" : "0") + "\n" + FragmentShaderBody;
}

// The uniform slicemap's fragment shader, whole (for callers that want the source).
const std::string UniformFragmentShader = FragmentSource(false, false);
const char* const FragmentShader = UniformFragmentShader.c_str();

// Conservative coverage (mode CONSERVATIVE): a voxel is set when the triangle
// touches its closed box. The geometry shader emits the rectangle of pixels
// whose (slightly dilated) squares meet the triangle's bounding box, parallel
// and degenerate triangles included; the fragment shader clips the triangle
// to its pixel's prism in 3D (Sutherland-Hodgman, z carried along the edges)
// and sets every slice between the clipped polygon's lowest and highest point.
// 'eps' (in pixels and slices) dilates the box so that float rounding never
// loses a touching triangle: false positives are possible, false negatives not.
const std::string ConservativeGeometryShader = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;
in vec3 tilePosition[];
uniform vec2 tileSize;
uniform float eps;
flat out vec3 p0;
flat out vec3 p1;
flat out vec3 p2;
void main()
{
  vec3 a = tilePosition[0], b = tilePosition[1], c = tilePosition[2];
  // pixels x whose square [x - eps, x + 1 + eps] meets [min, max]
  vec2 first = max(ceil(min(min(a.xy, b.xy), c.xy) - 1.0 - eps), vec2(0.0));
  vec2 last = min(floor(max(max(a.xy, b.xy), c.xy) + eps), tileSize - 1.0);
)" + std::string(TileRectangle) + R"(
  // A single row or column of pixels (most triangles of a dense mesh): one
  // thin triangle through its pixel centers and no others, instead of two.
  int count = 4;
  vec2 size = hi - lo;
  if (size.y == 1.0)
  {
    corners[0] = vec2(lo.x, lo.y + 0.25);
    corners[1] = vec2(lo.x + 2.0 * size.x, lo.y + 0.25);
    corners[2] = vec2(lo.x, lo.y + 0.75);
    count = 3;
  }
  else if (size.x == 1.0)
  {
    corners[0] = vec2(lo.x + 0.25, lo.y);
    corners[1] = vec2(lo.x + 0.25, lo.y + 2.0 * size.y);
    corners[2] = vec2(lo.x + 0.75, lo.y);
    count = 3;
  }
  if (count == 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      corners[i] = corners[i] / tileSize * 2.0 - 1.0;
    }
  }
)" + EmitCorners("count");

const std::string ConservativeFragmentShader = R"(#version 330 core
flat in vec3 p0;
flat in vec3 p1;
flat in vec3 p2;
uniform float sliceShift; // first slice of this pass
uniform int passSlices;
uniform float eps;
)" + std::string(MaskOutputs) + R"(
// bits first .. last (inclusive) of the word holding slices lo .. lo + 31
uint rangeWord(int first, int last, int lo)
{
  int a = max(first - lo, 0);
  int b = min(last - lo, 31);
  if (a > b) return 0u;
  uint upTo = (b == 31) ? 0xFFFFFFFFu : ((1u << uint(b + 1)) - 1u);
  return upTo & (0xFFFFFFFFu << uint(a));
}

uvec4 target(int first, int last, int t)
{
  int lo = t * 128;
  return uvec4(rangeWord(first, last, lo), rangeWord(first, last, lo + 32),
    rangeWord(first, last, lo + 64), rangeWord(first, last, lo + 96));
}

float zmin;
float zmax;

// The part of edge a-b inside the square lo-hi (Liang-Barsky) widens [zmin, zmax].
void clipEdge(vec3 a, vec3 b, vec2 lo, vec2 hi)
{
  vec3 d = b - a;
  float t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k)
  {
    if (d[k] == 0.0)
    {
      if (a[k] < lo[k] || a[k] > hi[k]) return;
    }
    else
    {
      float ta = (lo[k] - a[k]) / d[k];
      float tb = (hi[k] - a[k]) / d[k];
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    }
  }
  if (t0 > t1) return;
  float za = a.z + t0 * d.z, zb = a.z + t1 * d.z;
  zmin = min(zmin, min(za, zb));
  zmax = max(zmax, max(za, zb));
}

float edgeFunction(vec2 a, vec2 b, vec2 p)
{
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// A square corner inside the projected triangle widens [zmin, zmax] by the
// plane's depth there (clamped to the triangle's depth range).
void corner(vec2 p, vec3 n, float lowest, float highest)
{
  float w0 = edgeFunction(p0.xy, p1.xy, p);
  float w1 = edgeFunction(p1.xy, p2.xy, p);
  float w2 = edgeFunction(p2.xy, p0.xy, p);
  bool inside = (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0) || (w0 <= 0.0 && w1 <= 0.0 && w2 <= 0.0);
  if (!inside || n.z == 0.0) return;
  vec2 d = p - p0.xy;
  float z = clamp(p0.z - (n.x * d.x + n.y * d.y) / n.z, lowest, highest);
  zmin = min(zmin, z);
  zmax = max(zmax, z);
}

void main()
{
  vec2 lo = floor(gl_FragCoord.xy) - eps;
  vec2 hi = floor(gl_FragCoord.xy) + 1.0 + eps;
  // the triangle meets the prism over the square in a convex polygon whose
  // vertices are edge points inside the square or square corners inside it
  zmin = 3.0e38;
  zmax = -3.0e38;
  clipEdge(p0, p1, lo, hi);
  clipEdge(p1, p2, lo, hi);
  clipEdge(p2, p0, lo, hi);
  vec3 n = cross(p1 - p0, p2 - p0);
  float lowest = min(min(p0.z, p1.z), p2.z), highest = max(max(p0.z, p1.z), p2.z);
  corner(lo, n, lowest, highest);
  corner(vec2(hi.x, lo.y), n, lowest, highest);
  corner(vec2(lo.x, hi.y), n, lowest, highest);
  corner(hi, n, lowest, highest);
  if (zmin > zmax)
  {
    discard;
  }
  // slices k whose closed [k - eps, k + 1 + eps] meets [zmin, zmax]
  float f = max(ceil(zmin - sliceShift - 1.0 - eps), 0.0);
  float l = min(floor(zmax - sliceShift + eps), float(passSlices - 1));
  if (f > l)
  {
    discard;
  }
  int first = int(f), last = int(l);
)" + MaskWrites("first, last") + R"(}
)";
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
  GLuint Textures[MaxTargets] = {};
  int TextureSize[2] = { 0, 0 };
  int NumberOfTextures = 0;
  // RG32F: 0 the column ranges read by the adaptive pass, 1 the range pass's target
  GLuint RangeTextures[2] = { 0, 0 };
  int RangeSize[2][2] = { { 0, 0 }, { 0, 0 } };
  std::vector<uint32_t> Readback;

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
    std::fill(this->Textures, this->Textures + MaxTargets, 0);
    this->NumberOfTextures = 0;
    this->TextureSize[0] = this->TextureSize[1] = 0;
  }

  void ReleaseTextures()
  {
    if (this->NumberOfTextures)
    {
      glDeleteTextures(this->NumberOfTextures, this->Textures);
    }
    std::fill(this->Textures, this->Textures + MaxTargets, 0);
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
    vtkErrorMacro("The render window must be a vtkOpenGLRenderWindow, not a "
      << window->GetClassName() << ".");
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

bool vtkSlicemapGPUVoxelizer::Prepare(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, const char* vertexShader,
  const char* fragmentShader, const char* geometryShader, vtkShaderProgram*& program,
  int& tileSize, int& targetsPerPass, int& maxAttachments)
{
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  Internals& in = *this->Internal;
  double t0 = vtkTimerLog::GetUniversalTime();
  vtkOpenGLRenderWindow* win = in.Window;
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
  GLint maxTexture = 0, maxDrawBuffers = 0, maxColorAttachments = 0, maxViewport[2] = { 0, 0 };
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDrawBuffers);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxColorAttachments);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  this->MaximumTileSize = std::min<int>({ maxTexture, maxViewport[0], maxViewport[1] });
  tileSize = this->MaximumTileSize;
  if (this->TileSizeLimit > 0)
  {
    tileSize = std::min(tileSize, this->TileSizeLimit);
  }
  maxAttachments = maxColorAttachments;
  targetsPerPass = std::min<int>({ MaxTargets, maxDrawBuffers, maxColorAttachments });
  if (tileSize <= 0 || targetsPerPass <= 0)
  {
    vtkErrorMacro("The OpenGL context reports no usable render targets.");
    return false;
  }
  program = win->GetShaderCache()->ReadyShaderProgram(vertexShader, fragmentShader, geometryShader);
  if (!program || !program->GetCompiled())
  {
    vtkErrorMacro("Could not build the slicemap shader program.");
    return false;
  }
  if (!in.VAO)
  {
    glGenVertexArrays(1, &in.VAO);
    glGenBuffers(1, &in.VBO);
    glGenBuffers(1, &in.IBO);
    glGenFramebuffers(1, &in.FBO);
  }
  vtkOpenGLClearErrorMacro();
  double t1 = vtkTimerLog::GetUniversalTime();
  this->ContextSeconds = t1 - t0;

  glBindVertexArray(in.VAO);
  glBindBuffer(GL_ARRAY_BUFFER, in.VBO);
  glBufferData(GL_ARRAY_BUFFER, numPoints * 3 * sizeof(float), points, GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, in.IBO);
  glBufferData(
    GL_ELEMENT_ARRAY_BUFFER, numTriangles * 3 * sizeof(unsigned int), triangles, GL_STREAM_DRAW);
  GLint location = glGetAttribLocation(program->GetHandle(), "position");
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  this->UploadSeconds = vtkTimerLog::GetUniversalTime() - t1;
  return true;
}

bool vtkSlicemapGPUVoxelizer::Voxelize(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  uint32_t* planes)
{
  return this->Render(points, numPoints, triangles, numTriangles, nu, nv, ns, mode, nullptr, planes);
}

bool vtkSlicemapGPUVoxelizer::VoxelizeAdaptive(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  const float* ranges, uint32_t* planes)
{
  if (mode != SURFACE && mode != SOLID)
  {
    vtkErrorMacro("The adaptive slicemap supports surface and solid mode, not mode " << mode
                                                                                     << ".");
    return false;
  }
  if (!ranges)
  {
    vtkErrorMacro("VoxelizeAdaptive needs the columns' depth ranges.");
    return false;
  }
  return this->Render(points, numPoints, triangles, numTriangles, nu, nv, ns, mode, ranges, planes);
}

bool vtkSlicemapGPUVoxelizer::StartWork()
{
  this->ContextSeconds = this->UploadSeconds = this->RenderSeconds = this->ReadbackSeconds = 0;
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
  if (numTriangles == 0)
  {
    return true;
  }
  vtkShaderProgram* program = nullptr;
  int tileSize = 0, targetsPerPass = 0, maxAttachments = 0;
  const std::string fragment = FragmentSource(false, true);
  if (!this->Prepare(points, numPoints, triangles, numTriangles, VertexShader, fragment.c_str(),
        GeometryShader.c_str(), program, tileSize, targetsPerPass, maxAttachments))
  {
    return false;
  }
  vtkOpenGLRenderWindow* win = in.Window;
  vtkOpenGLState* state = win->GetState();
  state->PushFramebufferBindings();
  vtkSlicemapRendering::ScopedDrawState stateSaver(state);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendEquation(GL_MIN); // (near, -far): both minimized
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  state->vtkglBindFramebuffer(GL_FRAMEBUFFER, in.FBO);
  glDisable(GL_COLOR_LOGIC_OP); // the logic op would replace blending

  int tileW = std::min(nu, tileSize);
  int tileH = std::min(nv, tileSize);
  while (static_cast<double>(tileW) * tileH * 8.0 > MaxTargetBytes && std::max(tileW, tileH) > 1)
  {
    (tileW >= tileH ? tileW : tileH) = (std::max(tileW, tileH) + 1) / 2;
  }
  in.EnsureRangeTexture(1, tileW, tileH);
  glBindTexture(GL_TEXTURE_2D, 0);
  glFramebufferTexture2D(
    GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, in.RangeTextures[1], 0);
  for (int t = 1; t < MaxTargets && t < maxAttachments; ++t)
  {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, GL_TEXTURE_2D, 0, 0);
  }
  GLenum buffer = GL_COLOR_ATTACHMENT0;
  state->vtkglDrawBuffers(1, &buffer);
  bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (!ok)
  {
    vtkErrorMacro("The float depth-range framebuffer is incomplete on this GL implementation.");
  }
  double renderSeconds = 0, readbackSeconds = 0;
  std::vector<float> readback;
  for (int v0 = 0; v0 < nv && ok; v0 += tileH)
  {
    for (int u0 = 0; u0 < nu && ok; u0 += tileW)
    {
      const double r0 = vtkTimerLog::GetUniversalTime();
      const int w = std::min(tileW, nu - u0);
      const int h = std::min(tileH, nv - v0);
      const GLfloat far[4] = { NoCrossing, NoCrossing, 0.0f, 0.0f };
      glClearBufferfv(GL_COLOR, 0, far);
      state->vtkglViewport(0, 0, w, h);
      float tile[4] = { static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(w),
        static_cast<float>(h) };
      program->SetUniform2f("tileOrigin", tile);
      program->SetUniform2f("tileSize", tile + 2);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(numTriangles * 3), GL_UNSIGNED_INT, nullptr);
      glFinish();
      const double r1 = vtkTimerLog::GetUniversalTime();
      renderSeconds += r1 - r0;
      readback.resize(static_cast<size_t>(w) * h * 2);
      state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, w, h, GL_RG, GL_FLOAT, readback.data());
      for (int y = 0; y < h; ++y)
      {
        float* dst = ranges + 2 * (static_cast<vtkIdType>(v0 + y) * nu + u0);
        const float* src = readback.data() + static_cast<size_t>(y) * w * 2;
        for (int x = 0; x < w; ++x)
        {
          dst[2 * x] = src[2 * x];
          dst[2 * x + 1] = -src[2 * x + 1];
        }
      }
      readbackSeconds += vtkTimerLog::GetUniversalTime() - r1;
      GLenum error = glGetError();
      if (error != GL_NO_ERROR)
      {
        vtkErrorMacro("OpenGL error " << error << " while computing depth ranges.");
        ok = false;
      }
    }
  }
  state->vtkglBlendEquation(GL_FUNC_ADD);
  glBindVertexArray(0);
  state->PopFramebufferBindings();
  this->RenderSeconds = renderSeconds;
  this->ReadbackSeconds = readbackSeconds;
  return ok;
}

bool vtkSlicemapGPUVoxelizer::Render(const float* points, vtkIdType numPoints,
  const unsigned int* triangles, vtkIdType numTriangles, int nu, int nv, int ns, int mode,
  const float* ranges, uint32_t* planes)
{
  std::lock_guard<std::recursive_mutex> lock(GetGraphicsMutex());
  Internals& in = *this->Internal;
  if (!this->StartWork())
  {
    return false;
  }
  if (nu <= 0 || nv <= 0 || ns <= 0)
  {
    vtkErrorMacro("Grid sizes must be positive, got " << nu << " x " << nv << " x " << ns << ".");
    return false;
  }
  const vtkIdType wordsPerColumn = (ns + 31) / 32;
  const vtkIdType planeSize = static_cast<vtkIdType>(nu) * nv;
  std::fill(planes, planes + wordsPerColumn * planeSize, 0u);
  if (numTriangles == 0)
  {
    return true;
  }

  const bool conservative = mode == CONSERVATIVE;
  const bool adaptive = ranges != nullptr;
  const std::string fragment = adaptive ? FragmentSource(true, false) : std::string(FragmentShader);
  vtkShaderProgram* program = nullptr;
  int tileSize = 0, targetsPerPass = 0, maxAttachments = 0;
  if (!this->Prepare(points, numPoints, triangles, numTriangles, VertexShader,
        conservative ? ConservativeFragmentShader.c_str() : fragment.c_str(),
        conservative ? ConservativeGeometryShader.c_str() : GeometryShader.c_str(), program,
        tileSize, targetsPerPass, maxAttachments))
  {
    return false;
  }
  vtkOpenGLRenderWindow* win = in.Window;

  vtkOpenGLState* state = win->GetState();
  state->PushFramebufferBindings();
  vtkSlicemapRendering::ScopedDrawState stateSaver(state);
  state->vtkglDisable(GL_SCISSOR_TEST); // VTK may leave it on: every bit would read 0
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
  state->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  state->vtkglBindFramebuffer(GL_FRAMEBUFFER, in.FBO);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(mode == SOLID ? GL_XOR : GL_OR);
  if (conservative)
  {
    // float rounding of column coordinates grows with the grid's size
    const double largest = std::max({ nu, nv, ns });
    program->SetUniformf("eps", static_cast<float>(ConservativeMargin + 8.0 * largest * 0x1p-24));
  }
  else
  {
    program->SetUniformi("solid", mode == SOLID ? 1 : 0);
  }

  const int slicesPerPass = targetsPerPass * SlicesPerTarget;
  const int numPasses = (ns + slicesPerPass - 1) / slicesPerPass;
  const int numTargets = std::min(targetsPerPass, (ns + SlicesPerTarget - 1) / SlicesPerTarget);
  int tileW = std::min(nu, tileSize);
  int tileH = std::min(nv, tileSize);
  // Keep the render targets within MaxTargetBytes: smaller tiles, more of them.
  while (static_cast<double>(tileW) * tileH * 16.0 * numTargets > MaxTargetBytes &&
    std::max(tileW, tileH) > 1)
  {
    (tileW >= tileH ? tileW : tileH) = (std::max(tileW, tileH) + 1) / 2;
  }
  in.EnsureTextures(tileW, tileH, numTargets);
  int rangeUnit = -1;
  std::vector<float> tileRanges;
  if (adaptive)
  {
    in.EnsureRangeTexture(0, tileW, tileH);
    rangeUnit = win->GetTextureUnitManager()->Allocate();
    if (rangeUnit < 0)
    {
      vtkErrorMacro("No free texture unit for the column depth ranges.");
      glDisable(GL_COLOR_LOGIC_OP);
      glBindVertexArray(0);
      state->PopFramebufferBindings();
      return false;
    }
    state->vtkglActiveTexture(GL_TEXTURE0 + rangeUnit);
    glBindTexture(GL_TEXTURE_2D, in.RangeTextures[0]);
    program->SetUniformi("columnRanges", rangeUnit);
    program->SetUniformf("totalSlices", static_cast<float>(ns));
  }
  bool ok = true;
  double renderSeconds = 0, readbackSeconds = 0;
  for (int v0 = 0; v0 < nv && ok; v0 += tileH)
  {
    for (int u0 = 0; u0 < nu && ok; u0 += tileW)
    {
      const int w = std::min(tileW, nu - u0);
      const int h = std::min(tileH, nv - v0);
      if (adaptive)
      {
        tileRanges.resize(static_cast<size_t>(w) * h * 2);
        for (int y = 0; y < h; ++y)
        {
          std::copy(ranges + 2 * (static_cast<vtkIdType>(v0 + y) * nu + u0),
            ranges + 2 * (static_cast<vtkIdType>(v0 + y) * nu + u0 + w),
            tileRanges.data() + static_cast<size_t>(y) * w * 2);
        }
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RG, GL_FLOAT, tileRanges.data());
      }
      for (int pass = 0; pass < numPasses && ok; ++pass)
      {
        double r0 = vtkTimerLog::GetUniversalTime();
        const int passSlices = std::min(slicesPerPass, ns - pass * slicesPerPass);
        const int passWords = (passSlices + 31) / 32;
        const int passTargets = (passWords + 3) / 4; // only the targets these slices need
        GLenum buffers[MaxTargets];
        for (int t = 0; t < passTargets; ++t)
        {
          glFramebufferTexture2D(
            GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, GL_TEXTURE_2D, in.Textures[t], 0);
          buffers[t] = GL_COLOR_ATTACHMENT0 + t;
        }
        for (int t = passTargets; t < MaxTargets && t < maxAttachments; ++t)
        {
          glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + t, GL_TEXTURE_2D, 0, 0);
        }
        state->vtkglDrawBuffers(passTargets, buffers);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        {
          vtkErrorMacro("The integer slicemap framebuffer is incomplete on this GL implementation.");
          ok = false;
          break;
        }
        const GLuint zero[4] = { 0, 0, 0, 0 };
        for (int t = 0; t < passTargets; ++t)
        {
          glClearBufferuiv(GL_COLOR, t, zero);
        }
        state->vtkglViewport(0, 0, w, h);
        float tile[4] = { static_cast<float>(u0), static_cast<float>(v0), static_cast<float>(w),
          static_cast<float>(h) };
        program->SetUniform2f("tileOrigin", tile);
        program->SetUniform2f("tileSize", tile + 2); // width, height
        program->SetUniformf("sliceShift", static_cast<float>(pass * slicesPerPass));
        program->SetUniformi("passSlices", passSlices);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(numTriangles * 3), GL_UNSIGNED_INT, nullptr);
        glFinish();
        double r1 = vtkTimerLog::GetUniversalTime();
        renderSeconds += r1 - r0;

        // Read each target back and scatter its 4 channels into word planes.
        in.Readback.resize(static_cast<size_t>(w) * h * 4);
        for (int t = 0; t < passTargets; ++t)
        {
          state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0 + t);
          glReadPixels(0, 0, w, h, GL_RGBA_INTEGER, GL_UNSIGNED_INT, in.Readback.data());
          for (int c = 0; c < 4; ++c)
          {
            const vtkIdType word = pass * (slicesPerPass / 32) + t * 4 + c;
            if (word >= wordsPerColumn)
            {
              break;
            }
            uint32_t* plane = planes + word * planeSize;
            const uint32_t* src = in.Readback.data() + c;
            for (int y = 0; y < h; ++y)
            {
              uint32_t* dst = plane + static_cast<vtkIdType>(v0 + y) * nu + u0;
              const uint32_t* row = src + static_cast<size_t>(y) * w * 4;
              for (int x = 0; x < w; ++x)
              {
                dst[x] = row[4 * x];
              }
            }
          }
        }
        readbackSeconds += vtkTimerLog::GetUniversalTime() - r1;
        GLenum error = glGetError();
        if (error != GL_NO_ERROR)
        {
          vtkErrorMacro("OpenGL error " << error << " while voxelizing.");
          ok = false;
        }
      }
    }
  }
  if (adaptive)
  {
    glBindTexture(GL_TEXTURE_2D, 0);
    win->GetTextureUnitManager()->Free(rangeUnit);
    state->vtkglActiveTexture(GL_TEXTURE0);
  }
  glDisable(GL_COLOR_LOGIC_OP);
  glBindVertexArray(0);
  state->PopFramebufferBindings();
  this->RenderSeconds = renderSeconds;
  this->ReadbackSeconds = readbackSeconds;
  return ok;
}

void vtkSlicemapGPUVoxelizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->Internal->Window.Get() << "\n";
  os << indent << "TileSizeLimit: " << this->TileSizeLimit << "\n";
  os << indent << "MaximumTileSize: " << this->MaximumTileSize << "\n";
  os << indent << "ContextSeconds: " << this->ContextSeconds << "\n";
  os << indent << "UploadSeconds: " << this->UploadSeconds << "\n";
  os << indent << "RenderSeconds: " << this->RenderSeconds << "\n";
  os << indent << "ReadbackSeconds: " << this->ReadbackSeconds << "\n";
}

const char* vtkSlicemapGPUVoxelizer::GetGeometryShaderSource()
{
  return GeometryShader.c_str();
}

const char* vtkSlicemapGPUVoxelizer::GetFragmentShaderSource()
{
  return FragmentShader;
}
