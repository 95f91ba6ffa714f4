/**
 * @class   vtkSlicemapAutoVoxelizer
 * @brief   One voxelizer over both backends: the GPU filter or the exact one,
 *          chosen by Backend, by default from the OpenGL renderer.
 *
 * Backend GPU runs a vtkSlicemapVoxelizer, EXACT a vtkSlicemapExactVoxelizer,
 * and AUTO (the default) picks EXACT on a software rasterizer (Mesa's
 * llvmpipe, softpipe, swrast: there the CGAL backend is faster, see
 * docs/benchmark-backends.md) or where no OpenGL context can be made, GPU
 * otherwise. The renderer is that of the hidden context the GPU filter would
 * make (vtkSlicemapOffscreenWindow), asked once per process
 * (GetRendererString()). The choice is made again at each update, so a
 * changed Backend takes effect at the next one.
 *
 * Options, outputs, voxel semantics, streaming (update extents and pieces),
 * progress, AbortExecute, statistics and stage times are
 * vtkSlicemapVoxelizerBase's: the filter owns one internal voxelizer of each
 * backend, created on first use, gives the chosen one this filter's options,
 * a shallow copy of the input and the update extent requested of output 0,
 * updates it, and passes on its outputs (shallow copies), statistics, stage
 * times, progress and messages (errors and warnings become this filter's).
 * A tile sink (SetTileSink, as vtkSlicemapOpenVDBWriter sets it) goes to the
 * backend, so the writer streams tiles through this filter too. The
 * exact-only options UseSideOfTriangleMesh and UseConservativeFilter are
 * kept here and reach the exact backend; the GPU backend ignores them. The
 * GPU backend always owns its hidden window here (see
 * vtkSlicemapVoxelizer::SetRenderWindow for sharing one: use that filter).
 *
 * This is the class ParaView's "Voxelize" filter wraps (property Backend).
 *
 * @sa vtkSlicemapVoxelizerBase vtkSlicemapVoxelizer vtkSlicemapExactVoxelizer
 * vtkSmartVolumeMapper
 */
#ifndef vtkSlicemapAutoVoxelizer_h
#define vtkSlicemapAutoVoxelizer_h

#include "vtkFiltersSlicemapAutoModule.h" // for export macro
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSmartPointer.h" // for ivars

class vtkSlicemapExactVoxelizer;
class vtkSlicemapVoxelizer;

class VTKFILTERSSLICEMAPAUTO_EXPORT vtkSlicemapAutoVoxelizer : public vtkSlicemapVoxelizerBase
{
public:
  static vtkSlicemapAutoVoxelizer* New();
  vtkTypeMacro(vtkSlicemapAutoVoxelizer, vtkSlicemapVoxelizerBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Backends
  {
    AUTO = 0,
    GPU = 1,
    EXACT = 2
  };

  ///@{
  /**
   * Which voxelizer computes the volume: AUTO (default; see the class
   * description), GPU (vtkSlicemapVoxelizer) or EXACT
   * (vtkSlicemapExactVoxelizer).
   */
  vtkSetClampMacro(Backend, int, AUTO, EXACT);
  vtkGetMacro(Backend, int);
  void SetBackendToAuto() { this->SetBackend(AUTO); }
  void SetBackendToGPU() { this->SetBackend(GPU); }
  void SetBackendToExact() { this->SetBackend(EXACT); }
  const char* GetBackendAsString();
  ///@}

  /**
   * GPU or EXACT: the backend the next update uses (Backend with AUTO
   * resolved; may query the renderer).
   */
  int GetResolvedBackend() { return ChooseBackend(this->Backend); }

  /**
   * The backend the last update used: GPU or EXACT (AUTO before the first).
   */
  vtkGetMacro(LastBackend, int);

  /**
   * GPU or EXACT for a Backends value: AUTO gives EXACT on a software
   * renderer (IsSoftwareRenderer()) or without any OpenGL context, GPU
   * otherwise. The Python layer's backend "auto" is this.
   */
  static int ChooseBackend(int backend);

  /**
   * The OpenGL renderer string of the hidden context the GPU filter gets
   * (vtkSlicemapOffscreenWindow), "" when none can be made. Asked once per
   * process (it makes and drops a context), then remembered.
   */
  static const char* GetRendererString();

  /**
   * Seconds the renderer query of GetRendererString() took (0 before it).
   */
  static double GetRendererQuerySeconds();

  /**
   * True for Mesa's CPU rasterizers (a renderer string naming llvmpipe,
   * softpipe or swrast, in any case) and for "" (no context).
   */
  static bool IsSoftwareRenderer(const char* renderer);

  ///@{
  /**
   * The exact backend's options (see vtkSlicemapExactVoxelizer; defaults off
   * and on as there). The GPU backend has no such options and ignores them.
   */
  vtkSetMacro(UseSideOfTriangleMesh, vtkTypeBool);
  vtkGetMacro(UseSideOfTriangleMesh, vtkTypeBool);
  vtkBooleanMacro(UseSideOfTriangleMesh, vtkTypeBool);
  vtkSetMacro(UseConservativeFilter, vtkTypeBool);
  vtkGetMacro(UseConservativeFilter, vtkTypeBool);
  vtkBooleanMacro(UseConservativeFilter, vtkTypeBool);
  ///@}

  /**
   * The internal voxelizer the last update ran (nullptr before the first),
   * for what only that backend reports (the GPU core's limits,
   * vtkSlicemapExactVoxelizer::GetNumberOfOddColumns()). Read it; set
   * options on this filter, since it overwrites the backend's at each update.
   */
  vtkSlicemapVoxelizerBase* GetLastVoxelizer();

protected:
  vtkSlicemapAutoVoxelizer();
  ~vtkSlicemapAutoVoxelizer() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Never called: RequestData delegates whole updates to a backend filter.
  bool ComputeSlicemap(vtkPoints*, const std::vector<vtkIdType>&, const vtkSlicemapGrid&,
    const int[6], uint32_t*) override;
  bool ComputeAdaptiveSlicemap(vtkPoints*, const std::vector<vtkIdType>&, const vtkSlicemapGrid&,
    bool, double*, double*, uint32_t*) override;

  // The internal voxelizer of `backend` (GPU or EXACT) with this filter's options.
  vtkSlicemapVoxelizerBase* ConfigureBackend(int backend);
  // Update `backend` for output 0's requested extent; outputs and statistics copied here.
  bool UpdateBackend(vtkSlicemapVoxelizerBase* backend, vtkPolyData* input,
    vtkInformationVector* outputVector);
  void CopyStatistics(vtkSlicemapVoxelizerBase* backend);
  // The backend's ProgressEvent, ErrorEvent and WarningEvent as this filter's;
  // AbortExecute passed on.
  void ForwardProgress(vtkObject* caller, unsigned long event, void* callData);
  void ForwardMessage(vtkObject* caller, unsigned long event, void* callData);
  void IgnoreMessage(vtkObject* caller, unsigned long event, void* callData);

  int Backend = AUTO;
  int LastBackend = AUTO;
  vtkTypeBool UseSideOfTriangleMesh = 0;
  vtkTypeBool UseConservativeFilter = 1;
  vtkSmartPointer<vtkSlicemapVoxelizer> GPUVoxelizer;
  vtkSmartPointer<vtkSlicemapExactVoxelizer> ExactVoxelizer;

private:
  vtkSlicemapAutoVoxelizer(const vtkSlicemapAutoVoxelizer&) = delete;
  void operator=(const vtkSlicemapAutoVoxelizer&) = delete;
};

#endif
