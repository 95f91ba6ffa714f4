#include "vtkSlicemapTileSink.h"

vtkSlicemapTileSink::~vtkSlicemapTileSink() = default;
