// Private to RenderingSlicemap (not installed): shader sources from the
// glsl/ files, and for the render passes the scene's triangles kept on the
// GPU, slicemap textures and baking with the core's shaders.
#ifndef vtkSlicemapRenderingInternals_h
#define vtkSlicemapRenderingInternals_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkSlicemapRenderTarget.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkActor;
class vtkOpenGLRenderer;
class vtkPolyData;
class vtkRenderPass;
class vtkRenderState;
class vtkShaderProgram;

namespace vtkSlicemapRendering
{
/**
 * A shader file's source (glsl/NAME.glsl, a C string since the build) with
 * its //%VTK::Slicemap::Dec line replaced by `defines` (`#define` lines) and a
 * `#line` directive, so that compile errors give the file's own line numbers.
 */
std::string ShaderSource(const char* glsl, const std::string& defines = std::string());

/**
 * The window's program of these shader sources (geometry may be empty), or
 * nullptr with `error` naming `files` (the glsl/ files they come from) when
 * it does not compile or link; VTK logs the numbered source and GL's log.
 */
vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* window, const std::string& vertex,
  const std::string& geometry, const std::string& fragment, const std::string& files,
  std::string& error);

/**
 * Triangles of a list of actors in world coordinates, re-centred and
 * uploaded as float, their indices sorted by group. With a line width > 0
 * the actors' lines (polylines, strands of hair) are ribbons of that width:
 * two vertices a line point, p -/+ width / 2 * s, s the unit normal of the
 * plane through the line's tangent at p (p[i+1] - p[i-1], one-sided at the
 * ends) and the direction to the light, so each ribbon faces the light it is
 * baked for (FaceRibbons() places them). Consecutive points' vertices make
 * two triangles a segment, in the line's group.
 */
struct GeometryBuffer
{
  struct Group
  {
    double Opacity = 1.0;
    vtkIdType FirstTriangle = 0;
    vtkIdType NumberOfTriangles = 0;
  };
  unsigned int VAO = 0, VBO = 0, IBO = 0, FBO = 0;
  // With WithNormals set before Update(): each point's normal (the sum of
  // its triangles' area-weighted normals, unit) in NBO, for surface passes.
  bool WithNormals = false;
  unsigned int NBO = 0;
  bool AttributeBound = false;
  std::vector<double> Signature;
  double Center[3] = { 0, 0, 0 };
  double Bounds[6] = { 0, -1, 0, -1, 0, -1 };
  std::vector<Group> Groups; // the non-empty ones
  vtkIdType NumberOfTriangles = 0;
  // the ribbons' lines: world points (xyz), and where each line's points
  // start (one entry more than lines); their vertices follow the meshes'
  double LineWidth = 0;
  std::vector<double> LinePoints;
  std::vector<vtkIdType> LineStarts;
  vtkIdType FirstRibbonVertex = 0;

  /**
   * Upload the actors' triangles (polygons fanned, strips split; each actor's
   * matrix applied), actor a into group groupOf[a] of opacity
   * groupOpacity[groupOf[a]], unless actors, matrices, inputs and groups are
   * those of the last call. The context must be current.
   */
  void Update(const std::vector<vtkActor*>& actors, const std::vector<int>& groupOf,
    const std::vector<double>& groupOpacity, double lineWidth = 0);

  /**
   * Place the ribbons' vertices facing a light at `eye` (positional) or
   * shining along the unit `direction` (directional), into the vertex buffer
   * (context current). Nothing to do without lines.
   */
  void FaceRibbons(const double eye[3], const double direction[3], bool positional);

  /// Delete the GL objects (context current), then Forget().
  void Release();

  /// Drop the GL objects' names without GL calls (their context is gone).
  void Forget();

private:
  // The groups' triangles one after the other; Groups set to the non-empty ones.
  std::vector<unsigned int> SortByGroup(
    const std::vector<std::vector<unsigned int>>& indices, const std::vector<double>& groupOpacity);
  // The lines of pd (points from `base` in the world points) as ribbons:
  // their points kept, their triangles appended to `indices`, numbered from
  // the first ribbon vertex.
  void AppendRibbons(vtkPolyData* pd, vtkIdType base, const std::vector<double>& world,
    std::vector<unsigned int>& indices);
  // The points' unit normals from the triangles `indices` into NBO.
  void UploadNormals(const std::vector<double>& world, const std::vector<unsigned int>& indices);
  // World points re-centred to float, and the indices, into the GL buffers.
  void Upload(const std::vector<double>& world, const std::vector<unsigned int>& indices);
};

/// Triangles of one polydata (polygons fanned, strips split) appended to
/// `indices` (offset by `base`).
void AppendTriangles(vtkPolyData* pd, vtkIdType base, std::vector<unsigned int>& indices);

/// The actor's mapper input if it is a visible actor with a vtkPolyDataMapper
/// and points (the mapper updated), else nullptr.
vtkPolyData* CasterInput(vtkActor* actor);

/// A GL_TEXTURE_2D_ARRAY of GL_RGBA32UI, width x height x ceil(slices / 128) layers.
unsigned int CreateSlicemapTexture(int width, int height, int slices);

/**
 * A texture unit of the window's, held for a scope while a pass reads a 2D
 * texture (the columns' depth ranges) from it; none (Unit -1) without a
 * window. The destructor unbinds GL_TEXTURE_2D from the active unit (the
 * caller leaves this one active) and frees the unit.
 */
struct ScopedTextureUnit
{
  explicit ScopedTextureUnit(vtkOpenGLRenderWindow* window);
  ~ScopedTextureUnit();
  ScopedTextureUnit(const ScopedTextureUnit&) = delete;
  ScopedTextureUnit& operator=(const ScopedTextureUnit&) = delete;
  vtkOpenGLRenderWindow* Window;
  int Unit;
};

/// A GL_TEXTURE_2D of GL_RG32F, width x height: each column's (near, -far).
unsigned int CreateRangeTexture(int width, int height);

/// The columns' (near, -far) `texture` bound on texture unit `unit` (left
/// active) as the fitted fragment shader's columnRanges, of `slices` slices.
void BindColumnRangeTexture(vtkOpenGLRenderWindow* window, vtkShaderProgram* program, int unit,
  unsigned int texture, int slices);

/**
 * Voxelize the geometry's groups into their textures (textures[g] for
 * geometry.Groups[g]): world to column space by the projective row-major
 * `worldToColumn` (x, y columns in [0, width) x [0, height), z slices in
 * [0, slices)); surface (OR) or solid (XOR) as the GPU core does, 1024
 * slices a pass as the core takes them. With `ranges` (a texture of
 * BakeRanges()), each column's slices spread between its own near and far
 * crossing instead (the core's adaptive grid). Not tiled: the passes sample
 * each map as one texture, so width and height are bounded by
 * GL_MAX_TEXTURE_SIZE and GL_MAX_VIEWPORT_DIMS, the slices by 128
 * GL_MAX_ARRAY_TEXTURE_LAYERS. Returns false with `error` set (naming the
 * limit) when GL cannot.
 */
bool Bake(vtkOpenGLRenderWindow* window, GeometryBuffer& geometry, const double worldToColumn[16],
  int width, int height, int slices, bool solid, const std::vector<unsigned int>& textures,
  std::string& error, unsigned int ranges = 0);

/**
 * The core's depth range pass on the GPU: each column's nearest and farthest
 * crossing of all the geometry's triangles, in slice coordinates of
 * `worldToColumn`, as (near, -far) into `ranges` (CreateRangeTexture);
 * (3e38, 3e38) where nothing crosses. False with `error` when GL fails.
 */
bool BakeRanges(vtkOpenGLRenderWindow* window, GeometryBuffer& geometry,
  const double worldToColumn[16], int width, int height, unsigned int ranges, std::string& error);

/// Row-major double to GL's column-major float.
void ToGL(const double m[16], float out[16]);

/**
 * The window a pass renders into: ren's, when ren is a vtkOpenGLRenderer in a
 * vtkOpenGLRenderWindow, else nullptr. A pass's GL objects live in one
 * window, `current`, held weakly: the window owns its renderers and a
 * renderer its pass, so a pass that held its window would close the cycle
 * window -> renderer -> pass -> window and keep all of it (actors, mappers,
 * GL context) alive for ever. On a change of window the objects are released
 * in the old one first (pass->ReleaseGraphicsResources); whatever is left
 * then, or when `current` is null (never rendered, released, or its window
 * was destroyed with the context the objects lived in), is `forget()`ed:
 * names dropped without GL calls. `current` then holds the new window.
 */
vtkOpenGLRenderWindow* UseRenderWindow(vtkRenderPass* pass, vtkOpenGLRenderer* ren,
  vtkWeakPointer<vtkOpenGLRenderWindow>& current, const std::function<void()>& forget);

/**
 * The start of the Render() of a pass that draws through `delegate`: the
 * window to render into (UseRenderWindow() of the render state's renderer),
 * or nullptr after a warning of `pass` when there is no delegate (nothing is
 * rendered) or an error when the renderer is not a vtkOpenGLRenderer in a
 * vtkOpenGLRenderWindow.
 */
vtkOpenGLRenderWindow* StartRender(vtkRenderPass* pass, vtkRenderPass* delegate,
  const vtkRenderState* s, vtkWeakPointer<vtkOpenGLRenderWindow>& current,
  const std::function<void()>& forget);

/**
 * Whether the window's context offers OpenGL 3.3, which the passes need;
 * when not, an error of `pass`: "<needs> OpenGL 3.3; this context offers
 * M.N: <otherwise>." (`needs`: "Refraction needs", `otherwise`: what is
 * drawn instead).
 */
bool CheckOpenGL33(
  vtkRenderPass* pass, vtkOpenGLRenderWindow* win, const char* needs, const char* otherwise);

/**
 * For a pass's ReleaseGraphicsResources(w): when w is the window its GL
 * objects live in (`current`), release() them there if w can be made current,
 * and forget the window either way. A window being destroyed has already
 * cleared `current` (a weak pointer) when it calls this: its context, and the
 * objects in it, go with it.
 */
template <typename Release>
void ReleaseInWindow(vtkWindow* w, vtkWeakPointer<vtkOpenGLRenderWindow>& current, Release release)
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(w);
  if (win && win == current.GetPointer())
  {
    win->MakeCurrent();
    if (win->IsCurrent())
    {
      release();
    }
    current = nullptr;
  }
}
}

#endif
