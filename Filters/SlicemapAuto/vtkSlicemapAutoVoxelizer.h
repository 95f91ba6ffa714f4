// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapAutoVoxelizer
 * @brief   One voxelizer over both backend objects, the GPU's or the exact
 *          one, chosen by Backend, by default from the OpenGL renderer.
 *
 * Backend GPU runs a vtkSlicemapGPUBackend, EXACT a vtkSlicemapExactBackend,
 * and AUTO (the default) picks EXACT on a software rasterizer (Mesa's
 * llvmpipe, softpipe, swrast: there the CGAL backend is faster, see
 * docs/benchmark-backends.md) or where no OpenGL context can be made, GPU
 * otherwise. The renderer is that of the hidden context the GPU backend
 * would make, asked once per process (GetRendererString()); that context is
 * the one the GPU backend then uses (one context a process), or is dropped
 * when the choice is EXACT. The choice is made again at each update, so a
 * changed Backend takes effect at the next one.
 *
 * The filter is vtkSlicemapVoxelizerBase with both backend objects, made
 * with it: each update sets the chosen one as its slicemap backend
 * (GetSlicemapBackend() is then the one the last update ran; a backend set
 * with SetSlicemapBackend() is replaced at the next update) and runs it as
 * vtkSlicemapVoxelizer and vtkSlicemapExactVoxelizer run theirs, so
 * options, outputs, voxel semantics, streaming (update extents and pieces),
 * tile sinks, progress, AbortExecute, statistics, stage times and messages
 * are this filter's own, with nothing copied. Options only one backend has
 * are set on its object: GetExactBackend()->SetUseConservativeFilter(0),
 * GetGPUBackend()->SetRenderWindow(window); UseSideOfTriangleMesh and
 * UseConservativeFilter also have setters here, which set the exact
 * backend's (for ParaView's properties). The backend that is not chosen
 * ignores the other's options.
 *
 * This is the class ParaView's "Voxelize" filter wraps (property Backend).
 *
 * @sa vtkSlicemapVoxelizerBase vtkSlicemapGPUBackend vtkSlicemapExactBackend
 * vtkSlicemapVoxelizer vtkSlicemapExactVoxelizer vtkSmartVolumeMapper
 */
#ifndef vtkSlicemapAutoVoxelizer_h
#define vtkSlicemapAutoVoxelizer_h

#include "vtkFiltersSlicemapAutoModule.h" // for export macro
#include "vtkSlicemapBackend.h"           // for vtkSlicemapForwardBooleanMacro
#include "vtkSlicemapVoxelizerBase.h"
#include "vtkSmartPointer.h" // for ivars

class vtkSlicemapExactBackend;
class vtkSlicemapGPUBackend;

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
   * Which backend computes the volume: AUTO (default; see the class
   * description), GPU (vtkSlicemapGPUBackend) or EXACT
   * (vtkSlicemapExactBackend).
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
   * otherwise. AUTO resolved to EXACT drops the renderer query's context
   * (vtkSlicemapGPUBackend::ReleaseRendererQueryWindow()).
   */
  static int ChooseBackend(int backend);

  /**
   * The OpenGL renderer string of the hidden context the GPU backend gets,
   * "" when none can be made: vtkSlicemapGPUBackend::GetRendererString().
   */
  static const char* GetRendererString();

  /**
   * Seconds the renderer query of GetRendererString() took (the query is
   * made here if it was not yet).
   */
  static double GetRendererQuerySeconds();

  /**
   * True for Mesa's CPU rasterizers (a renderer string naming llvmpipe,
   * softpipe or swrast, in any case) and for "" (no context).
   */
  static bool IsSoftwareRenderer(const char* renderer);

  ///@{
  /**
   * The backend objects (made with the filter, never nullptr): for the
   * options only one of them has.
   */
  vtkSlicemapGPUBackend* GetGPUBackend();
  vtkSlicemapExactBackend* GetExactBackend();
  ///@}

  ///@{
  /**
   * The exact backend's options, set on GetExactBackend() (see
   * vtkSlicemapExactBackend; defaults off and on as there). The GPU backend
   * has no such options.
   */
  vtkSlicemapForwardBooleanMacro(UseSideOfTriangleMesh);
  vtkSlicemapForwardBooleanMacro(UseConservativeFilter);
  ///@}

  /**
   * This filter's modification time and both backends'.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkSlicemapAutoVoxelizer();
  ~vtkSlicemapAutoVoxelizer() override;

  // Choose the backend object, then the base's update with it.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Backend = AUTO;
  int LastBackend = AUTO;
  vtkSmartPointer<vtkSlicemapGPUBackend> GPUBackend;
  vtkSmartPointer<vtkSlicemapExactBackend> ExactBackend;

private:
  vtkSlicemapAutoVoxelizer(const vtkSlicemapAutoVoxelizer&) = delete;
  void operator=(const vtkSlicemapAutoVoxelizer&) = delete;
};

#endif
