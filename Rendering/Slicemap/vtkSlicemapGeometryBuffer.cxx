// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapGeometryBuffer.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkSmartPointer.h"

#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK >= 9.3
#else
#include "vtk_glew.h"
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vtkSlicemapRendering
{
void AppendTriangles(vtkPolyData* pd, vtkIdType base, std::vector<unsigned int>& indices)
{
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = pd->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      indices.push_back(static_cast<unsigned int>(base + ids[0]));
      indices.push_back(static_cast<unsigned int>(base + ids[k]));
      indices.push_back(static_cast<unsigned int>(base + ids[k + 1]));
    }
  }
  vtkCellArray* strips = pd->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      const bool even = (k % 2) == 0;
      indices.push_back(static_cast<unsigned int>(base + ids[k]));
      indices.push_back(static_cast<unsigned int>(base + ids[even ? k + 1 : k + 2]));
      indices.push_back(static_cast<unsigned int>(base + ids[even ? k + 2 : k + 1]));
    }
  }
}

std::vector<vtkPolyData*> CasterInputs(vtkActor* actor)
{
  std::vector<vtkPolyData*> inputs;
  auto* mapper =
    actor && actor->GetVisibility() ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  if (!mapper)
  {
    return inputs;
  }
  mapper->Update();
  vtkDataObject* input = mapper->GetInputDataObject(0, 0);
  auto take = [&inputs](vtkDataObject* leaf)
  {
    auto* pd = vtkPolyData::SafeDownCast(leaf);
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      inputs.push_back(pd);
    }
  };
  auto* composite = vtkCompositeDataSet::SafeDownCast(input);
  if (!composite)
  {
    take(input);
    return inputs;
  }
  auto* compositeMapper = vtkCompositePolyDataMapper2::SafeDownCast(mapper);
  vtkCompositeDataDisplayAttributes* shown =
    compositeMapper ? compositeMapper->GetCompositeDataDisplayAttributes() : nullptr;
  vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    if (!shown || !shown->HasBlockVisibility(leaf) || shown->GetBlockVisibility(leaf))
    {
      take(leaf);
    }
  }
  return inputs;
}

namespace
{
// What Update() uploads, to skip an unchanged scene: each caster (actor,
// input time, group, matrix) and the groups' opacities.
std::vector<double> UploadSignature(const std::vector<vtkActor*>& actors,
  const std::vector<std::vector<vtkPolyData*>>& inputs, const std::vector<int>& groupOf,
  const std::vector<double>& groupOpacity, double lineWidth)
{
  std::vector<double> signature(1, lineWidth);
  for (size_t a = 0; a < actors.size(); ++a)
  {
    vtkMatrix4x4* m = actors[a]->GetMatrix();
    signature.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(actors[a])));
    for (vtkPolyData* pd : inputs[a])
    {
      signature.push_back(static_cast<double>(reinterpret_cast<uintptr_t>(pd)));
      signature.push_back(static_cast<double>(pd->GetMTime()));
    }
    signature.push_back(groupOf[a]);
    signature.insert(signature.end(), &m->Element[0][0], &m->Element[0][0] + 16);
  }
  signature.insert(signature.end(), groupOpacity.begin(), groupOpacity.end());
  return signature;
}

// The points of pd moved by the matrix m, appended to `world` (xyz); `bounds` grown.
void AppendWorldPoints(
  vtkPolyData* pd, vtkMatrix4x4* m, std::vector<double>& world, double bounds[6])
{
  const vtkIdType np = pd->GetNumberOfPoints();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[4] = { 0, 0, 0, 1 };
    pd->GetPoint(i, p);
    double q[4];
    m->MultiplyPoint(p, q);
    for (int k = 0; k < 3; ++k)
    {
      world.push_back(q[k] / q[3]);
      bounds[2 * k] = std::min(bounds[2 * k], q[k] / q[3]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], q[k] / q[3]);
    }
  }
}
}

void GeometryBuffer::Update(const std::vector<vtkActor*>& actors, const std::vector<int>& groupOf,
  const std::vector<double>& groupOpacity, double lineWidth)
{
  std::vector<std::vector<vtkPolyData*>> inputs;
  for (vtkActor* actor : actors)
  {
    inputs.push_back(CasterInputs(actor));
  }
  std::vector<double> signature = UploadSignature(actors, inputs, groupOf, groupOpacity, lineWidth);
  if (signature == this->Signature && this->VAO)
  {
    return;
  }
  this->Signature = signature;
  this->LineWidth = lineWidth;
  this->LinePoints.clear();
  this->LineStarts.assign(1, 0);
  std::vector<double> world;
  std::vector<std::vector<unsigned int>> indices(groupOpacity.size()), ribbons(indices);
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (size_t a = 0; a < actors.size(); ++a)
  {
    for (vtkPolyData* pd : inputs[a])
    {
      const vtkIdType base = static_cast<vtkIdType>(world.size() / 3);
      AppendWorldPoints(pd, actors[a]->GetMatrix(), world, bounds);
      AppendTriangles(pd, base, indices[groupOf[a]]);
      this->AppendRibbons(pd, base, world, ribbons[groupOf[a]]);
    }
  }
  // the ribbons' vertices after the meshes' points, placed by FaceRibbons
  this->FirstRibbonVertex = static_cast<vtkIdType>(world.size() / 3);
  for (size_t g = 0; g < ribbons.size(); ++g)
  {
    for (unsigned int i : ribbons[g])
    {
      indices[g].push_back(static_cast<unsigned int>(this->FirstRibbonVertex + i));
    }
  }
  world.resize(world.size() + 2 * this->LinePoints.size());
  const double pad = this->LinePoints.empty() ? 0.0 : 0.5 * lineWidth; // the ribbons' reach
  for (int k = 0; k < 6; ++k)
  {
    this->Bounds[k] = bounds[k] + (k % 2 ? pad : -pad);
  }
  for (int k = 0; k < 3; ++k)
  {
    this->Center[k] = world.empty() ? 0.0 : 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  const std::vector<unsigned int> sorted = this->SortByGroup(indices, groupOpacity);
  this->Upload(world, sorted);
  if (this->WithNormals)
  {
    this->UploadNormals(world, sorted);
  }
}

void GeometryBuffer::UploadNormals(
  const std::vector<double>& world, const std::vector<unsigned int>& indices)
{
  std::vector<double> sum(world.size(), 0.0);
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
  {
    const double* a = &world[3 * indices[t]];
    const double* b = &world[3 * indices[t + 1]];
    const double* c = &world[3 * indices[t + 2]];
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3]; // twice the triangle's area along its normal
    vtkMath::Cross(ab, ac, n);
    for (int v = 0; v < 3; ++v)
    {
      for (int k = 0; k < 3; ++k)
      {
        sum[3 * indices[t + v] + k] += n[k];
      }
    }
  }
  std::vector<float> normals(sum.size());
  for (size_t i = 0; i + 2 < sum.size(); i += 3)
  {
    vtkMath::Normalize(&sum[i]);
    std::copy(&sum[i], &sum[i] + 3, normals.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (!this->NBO)
  {
    glGenBuffers(1, &this->NBO);
  }
  glBindBuffer(GL_ARRAY_BUFFER, this->NBO);
  glBufferData(GL_ARRAY_BUFFER, normals.size() * sizeof(float), normals.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GeometryBuffer::AppendRibbons(vtkPolyData* pd, vtkIdType base,
  const std::vector<double>& world, std::vector<unsigned int>& indices)
{
  vtkCellArray* lines = pd->GetLines();
  if (!(this->LineWidth > 0) || lines->GetNumberOfCells() == 0)
  {
    return;
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
  {
    if (n < 2)
    {
      continue;
    }
    // vertex 2i: point i - width / 2 * s, 2i + 1: point i + width / 2 * s
    const auto first = static_cast<unsigned int>(2 * (this->LinePoints.size() / 3));
    for (vtkIdType k = 0; k < n; ++k)
    {
      const double* p = &world[3 * (base + ids[k])];
      this->LinePoints.insert(this->LinePoints.end(), p, p + 3);
    }
    for (unsigned int k = 0; k + 1 < static_cast<unsigned int>(n); ++k)
    {
      const unsigned int l0 = first + 2 * k, r0 = l0 + 1, l1 = l0 + 2, r1 = l0 + 3;
      indices.insert(indices.end(), { l0, r0, l1, r0, r1, l1 });
    }
    this->LineStarts.push_back(static_cast<vtkIdType>(this->LinePoints.size() / 3));
  }
}

namespace
{
// Unit normal of the plane through the tangent t and the direction to the
// light l; a tangent along l (the ribbon seen end on) takes any normal of t.
void RibbonSide(const double t[3], const double l[3], double side[3])
{
  vtkMath::Cross(t, l, side);
  if (vtkMath::Normalize(side) > 1e-12 * vtkMath::Norm(t) * vtkMath::Norm(l))
  {
    return;
  }
  const double axis[3] = { std::abs(t[0]) < 0.5 * vtkMath::Norm(t) ? 1.0 : 0.0,
    std::abs(t[0]) < 0.5 * vtkMath::Norm(t) ? 0.0 : 1.0, 0.0 };
  vtkMath::Cross(t, axis, side);
  vtkMath::Normalize(side);
}
}

void GeometryBuffer::FaceRibbons(const double eye[3], const double direction[3], bool positional)
{
  if (this->LinePoints.empty() || !this->VAO)
  {
    return;
  }
  const double h = 0.5 * this->LineWidth;
  const double* p = this->LinePoints.data();
  std::vector<float> vertices(2 * this->LinePoints.size());
  for (size_t line = 0; line + 1 < this->LineStarts.size(); ++line)
  {
    const vtkIdType first = this->LineStarts[line], last = this->LineStarts[line + 1] - 1;
    for (vtkIdType i = first; i <= last; ++i)
    {
      const double* next = p + 3 * std::min(i + 1, last);
      const double* prev = p + 3 * std::max(i - 1, first);
      const double* x = p + 3 * i;
      const double t[3] = { next[0] - prev[0], next[1] - prev[1], next[2] - prev[2] };
      const double l[3] = { positional ? eye[0] - x[0] : -direction[0],
        positional ? eye[1] - x[1] : -direction[1], positional ? eye[2] - x[2] : -direction[2] };
      double s[3];
      RibbonSide(t, l, s);
      for (int k = 0; k < 3; ++k)
      {
        vertices[6 * i + k] = static_cast<float>(x[k] - h * s[k] - this->Center[k]);
        vertices[6 * i + 3 + k] = static_cast<float>(x[k] + h * s[k] - this->Center[k]);
      }
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferSubData(GL_ARRAY_BUFFER, this->FirstRibbonVertex * 3 * sizeof(float),
    vertices.size() * sizeof(float), vertices.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

std::vector<unsigned int> GeometryBuffer::SortByGroup(
  const std::vector<std::vector<unsigned int>>& indices, const std::vector<double>& groupOpacity)
{
  std::vector<unsigned int> all;
  this->Groups.clear();
  for (size_t g = 0; g < indices.size(); ++g)
  {
    Group group;
    group.Opacity = groupOpacity[g];
    group.FirstTriangle = static_cast<vtkIdType>(all.size() / 3);
    group.NumberOfTriangles = static_cast<vtkIdType>(indices[g].size() / 3);
    all.insert(all.end(), indices[g].begin(), indices[g].end());
    if (group.NumberOfTriangles > 0)
    {
      this->Groups.push_back(group);
    }
  }
  this->NumberOfTriangles = static_cast<vtkIdType>(all.size() / 3);
  return all;
}

void GeometryBuffer::Upload(const std::vector<double>& world, const std::vector<unsigned int>& all)
{
  std::vector<float> points(world.size());
  for (size_t i = 0; i < world.size(); ++i)
  {
    points[i] = static_cast<float>(world[i] - this->Center[i % 3]);
  }
  if (!this->VAO)
  {
    glGenVertexArrays(1, &this->VAO);
    glGenBuffers(1, &this->VBO);
    glGenBuffers(1, &this->IBO);
    glGenFramebuffers(1, &this->FBO);
  }
  glBindVertexArray(this->VAO);
  glBindBuffer(GL_ARRAY_BUFFER, this->VBO);
  glBufferData(GL_ARRAY_BUFFER, points.size() * sizeof(float), points.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, this->IBO);
  glBufferData(
    GL_ELEMENT_ARRAY_BUFFER, all.size() * sizeof(unsigned int), all.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  this->AttributeBound = false;
}

void GeometryBuffer::Release()
{
  if (this->VAO)
  {
    GLuint buffers[] = { this->VBO, this->IBO };
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &this->VAO);
    glDeleteFramebuffers(1, &this->FBO);
  }
  if (this->NBO)
  {
    glDeleteBuffers(1, &this->NBO);
  }
  this->Forget();
}

void GeometryBuffer::Forget()
{
  this->VAO = this->VBO = this->IBO = this->FBO = this->NBO = 0;
  this->AttributeBound = false;
  this->Signature.clear();
  this->Groups.clear();
  this->NumberOfTriangles = 0;
  this->LinePoints.clear();
  this->LineStarts.clear();
  this->FirstRibbonVertex = 0;
}
}
