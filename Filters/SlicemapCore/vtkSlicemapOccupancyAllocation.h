// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOccupancyAllocation
 * @brief   Private: the Occupancy array of an update, allocated before the
 *          slicemap is computed so that its memory is ready when the bits are
 *          unpacked into it.
 *
 * At 1024^3 the kernel's page faults of a fresh 1 GiB array cost 0.3-0.4 s
 * on the project's 2-core VM (memset or MAP_POPULATE alike), a third of the
 * update. Two ways to spare them:
 * - the previous update's array, when no one but the output holds it, is
 *   refilled in place, as vtkImageData::AllocateScalars does;
 * - a fresh array has one byte a page written by a second thread while the
 *   slicemap is computed (on a GPU the CPU only waits meanwhile).
 * Finish() waits for that thread; the destructor too, so an update that
 * fails halfway leaves no thread behind. A label volume's "Labels" array is
 * kept likewise, for vtkSlicemapLabelOverlap::Paint to refill (TakeLabels).
 */
#ifndef vtkSlicemapOccupancyAllocation_h
#define vtkSlicemapOccupancyAllocation_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <thread> // for std::thread

class vtkDataArray;
class vtkImageData;
class vtkUnsignedCharArray;

class vtkSlicemapOccupancyAllocation
{
public:
  /// The output's Occupancy array if unshared, before the output is cleared.
  explicit vtkSlicemapOccupancyAllocation(vtkImageData* output);
  ~vtkSlicemapOccupancyAllocation();

  /// An array of `count` values: the kept one if its size fits, else a new
  /// one whose pages start being touched now.
  void Start(vtkIdType count);

  /// The array of Start(), its pages in memory; nullptr without Start().
  vtkUnsignedCharArray* Finish();
  /// The output's Labels array if it was unshared (then held only by the caller), else null.
  vtkSmartPointer<vtkDataArray> TakeLabels();

  vtkSlicemapOccupancyAllocation(const vtkSlicemapOccupancyAllocation&) = delete;
  void operator=(const vtkSlicemapOccupancyAllocation&) = delete;

private:
  vtkSmartPointer<vtkUnsignedCharArray> Array;
  vtkSmartPointer<vtkDataArray> Labels;
  std::thread PageToucher;
};

#endif
