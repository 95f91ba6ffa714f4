// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOFFReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSlicemapOFFTokenizer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>    // for std::min, std::max, std::copy
#include <cstdint>      // for uint64_t
#include <filesystem>   // for file status and size
#include <fstream>      // for std::ifstream
#include <limits>       // for std::numeric_limits
#include <memory>       // for std::unique_ptr
#include <new>          // for std::bad_alloc
#include <sstream>      // for std::ostringstream
#include <string>       // for std::string
#include <string_view>  // for std::string_view
#include <system_error> // for std::errc, std::error_code

vtkStandardNewMacro(vtkSlicemapOFFReader);

namespace
{
using Tokenizer = vtkSlicemapOFFTokenizer;

//------------------------------------------------------------------------------
// Header keyword: [ST][C][N]OFF.
struct OFFKeyword
{
  bool TextureCoords = false;
  bool Colors = false;
  bool Normals = false;
};

enum class KeywordStatus
{
  Ok,
  Homogeneous,  // 4OFF
  NDimensional, // nOFF
  NotOFF
};

// Strip the ST, C and N prefixes (each at most once, in any order) into kw.
std::string_view StripKeywordPrefixes(std::string_view tok, OFFKeyword& kw)
{
  for (;;)
  {
    if (!kw.TextureCoords && tok.substr(0, 2) == "ST")
    {
      kw.TextureCoords = true;
      tok.remove_prefix(2);
    }
    else if (!kw.Colors && tok.substr(0, 1) == "C")
    {
      kw.Colors = true;
      tok.remove_prefix(1);
    }
    else if (!kw.Normals && tok.substr(0, 1) == "N")
    {
      kw.Normals = true;
      tok.remove_prefix(1);
    }
    else
    {
      return tok;
    }
  }
}

KeywordStatus ParseKeyword(std::string_view tok, OFFKeyword& kw)
{
  kw = OFFKeyword();
  tok = StripKeywordPrefixes(tok, kw);
  if (tok == "OFF")
  {
    return KeywordStatus::Ok;
  }
  if (tok.size() > 3 && tok.substr(tok.size() - 3) == "OFF")
  {
    const std::string_view rest = tok.substr(0, tok.size() - 3);
    if (rest.find_first_not_of("4n") == std::string_view::npos)
    {
      return rest.find('n') != std::string_view::npos ? KeywordStatus::NDimensional
                                                      : KeywordStatus::Homogeneous;
    }
  }
  return KeywordStatus::NotOFF;
}

std::string KeywordName(const OFFKeyword& kw)
{
  return std::string(kw.TextureCoords ? "ST" : "") + (kw.Colors ? "C" : "") +
    (kw.Normals ? "N" : "") + "OFF";
}

// True when the tokenizer stands on a supported header keyword (not BINARY).
bool AtSupportedKeyword(Tokenizer& s, OFFKeyword& kw)
{
  if (!s.SeekData() || ParseKeyword(s.Token(), kw) != KeywordStatus::Ok)
  {
    return false;
  }
  s.SkipToken();
  s.SkipBlanks();
  return s.AtLineEnd() || s.Token() != "BINARY";
}

//------------------------------------------------------------------------------
// A vtkIdTypeArray filled through a raw pointer with amortised growth.
class IdBuffer
{
public:
  IdBuffer()
    : Array(vtkSmartPointer<vtkIdTypeArray>::New())
  {
  }

  void Reserve(vtkIdType n)
  {
    if (n > this->Capacity)
    {
      // Resize keeps the values and may give more room than asked.
      if (!this->Array->Resize(n))
      {
        throw std::bad_alloc();
      }
      this->Ptr = this->Array->GetPointer(0);
      this->Capacity = this->Array->GetSize();
    }
  }

  void Push(vtkIdType v)
  {
    if (this->Size == this->Capacity)
    {
      this->Reserve(std::max<vtkIdType>(64, 2 * this->Capacity));
    }
    this->Ptr[this->Size++] = v;
  }

  // Trim to the values pushed and hand the array over.
  vtkIdTypeArray* Finish()
  {
    this->Array->SetNumberOfValues(this->Size);
    this->Ptr = nullptr;
    this->Capacity = 0;
    return this->Array;
  }

  vtkSmartPointer<vtkIdTypeArray> Array;
  vtkIdType* Ptr = nullptr;
  vtkIdType Size = 0;
  vtkIdType Capacity = 0;
};

// Offsets and connectivity of one cell array being built.
struct CellBuilder
{
  IdBuffer Offsets;
  IdBuffer Connectivity;
  vtkIdType NumberOfCells = 0;

  CellBuilder() { this->Offsets.Push(0); }

  vtkSmartPointer<vtkCellArray> Build()
  {
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    if (this->NumberOfCells > 0)
    {
      vtkIdTypeArray* offsets = this->Offsets.Finish();
      vtkIdTypeArray* conn = this->Connectivity.Finish();
      cells->SetData(offsets, conn);
    }
    return cells;
  }
};

struct OFFMesh
{
  vtkSmartPointer<vtkPoints> Points;
  vtkSmartPointer<vtkCellArray> Verts;
  vtkSmartPointer<vtkCellArray> Lines;
  vtkSmartPointer<vtkCellArray> Polys;
  std::string Warning;
};

//------------------------------------------------------------------------------
// Whole files into memory, NUL terminated. Each returns false with a message.
namespace fs = std::filesystem;

bool CheckPath(const fs::path& path, fs::file_status& st, std::string& error)
{
  std::error_code ec;
  st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
  {
    error = "cannot access the file (" + ec.message() + ")";
    return false;
  }
  if (ec || !fs::exists(st))
  {
    error = "file does not exist";
    return false;
  }
  if (fs::is_directory(st))
  {
    error = "is a directory, not a file";
    return false;
  }
  return true;
}

// A pipe or device: size unknown, read until its end.
bool ReadStream(std::ifstream& in, size_t maxBytes, std::unique_ptr<char[]>& buffer, size_t& size,
  std::string& error)
{
  std::string data;
  char chunk[65536];
  while (data.size() < maxBytes && in)
  {
    in.read(chunk, static_cast<std::streamsize>(std::min(sizeof(chunk), maxBytes - data.size())));
    data.append(chunk, static_cast<size_t>(in.gcount()));
  }
  if (in.bad())
  {
    error = "read error";
    return false;
  }
  size = data.size();
  buffer.reset(new char[size + 1]);
  std::copy(data.begin(), data.end(), buffer.get());
  buffer[size] = '\0';
  return true;
}

bool ReadRegularFile(const fs::path& path, std::ifstream& in, size_t maxBytes,
  std::unique_ptr<char[]>& buffer, size_t& size, std::string& error)
{
  std::error_code ec;
  const uintmax_t fileSize = fs::file_size(path, ec);
  if (ec)
  {
    error = "cannot determine the file size (" + ec.message() + ")";
    return false;
  }
  if (fileSize >= std::numeric_limits<size_t>::max() ||
    fileSize > static_cast<uintmax_t>(std::numeric_limits<std::streamsize>::max()))
  {
    error = "file is too large for this machine's address space";
    return false;
  }
  const size_t wanted = static_cast<size_t>(std::min<uintmax_t>(fileSize, maxBytes));
  buffer.reset(new char[wanted + 1]);
  in.read(buffer.get(), static_cast<std::streamsize>(wanted));
  size = static_cast<size_t>(in.gcount());
  if (size < wanted && in.bad())
  {
    error = "read error";
    return false;
  }
  buffer[size] = '\0';
  return true;
}

bool LoadFile(const char* fileName, std::unique_ptr<char[]>& buffer, size_t& size,
  std::string& error, size_t maxBytes = std::numeric_limits<size_t>::max())
{
  const fs::path path(fileName);
  fs::file_status st;
  if (!CheckPath(path, st, error))
  {
    return false;
  }
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in)
  {
    error = "cannot open the file for reading";
    return false;
  }
  return fs::is_regular_file(st) ? ReadRegularFile(path, in, maxBytes, buffer, size, error)
                                 : ReadStream(in, maxBytes, buffer, size, error);
}

//------------------------------------------------------------------------------
// The OFF grammar over the tokenizer: header, counts, vertices, faces.
class OFFParser
{
public:
  OFFParser(const char* begin, const char* end, vtkAlgorithm* progress)
    : S(Tokenizer::SkipBOM(begin, end), end)
    , Progress(progress)
    , TotalBytes(static_cast<double>(end - begin))
  {
  }

  bool Parse(OFFMesh& mesh)
  {
    return this->ReadHeader() && this->ReadCounts() && this->ReadVertices(mesh) &&
      this->ReadFaces(mesh);
  }
  bool WasAborted() const { return this->Aborted; }

  std::string Error;

private:
  bool Fail(const std::string& msg)
  {
    this->Error = msg;
    return false;
  }
  std::string AtLine() const { return " at line " + std::to_string(this->S.GetLine()); }
  std::string TokenHere()
  {
    this->S.SkipBlanks();
    return Tokenizer::Printable(this->S.Token());
  }
  // Bytes from the position to the end, plus one for a last line without its terminator.
  uint64_t BytesLeft() const
  {
    return static_cast<uint64_t>(this->S.GetEnd() - this->S.GetPosition()) + 1;
  }
  bool NumberError(Tokenizer::Status st, const std::string& what, bool integer = false);
  bool ReadHeader();
  bool ReadCounts();
  bool ReadCountNumbers(long long counts[3]);
  bool CheckCountsFit();
  bool ReadVertices(OFFMesh& mesh);
  bool ReadVertex(vtkIdType i, double* x);
  bool SkipVertexExtras(vtkIdType i, int minExtra);
  std::string ExtrasMessage(vtkIdType i, int extra, int minExtra) const;
  bool ReadFaces(OFFMesh& mesh);
  bool ReadFace(vtkIdType f, CellBuilder& verts, CellBuilder& lines, CellBuilder& polys);
  bool SkipFaceColor(vtkIdType f);
  bool Report();

  Tokenizer S;
  vtkAlgorithm* Progress;
  double TotalBytes;
  OFFKeyword Keyword;
  long long NumberOfVertices = 0;
  long long NumberOfFaces = 0;
  bool Aborted = false;
};

bool OFFParser::NumberError(Tokenizer::Status st, const std::string& what, bool integer)
{
  if (st == Tokenizer::OUT_OF_RANGE)
  {
    return this->Fail("number " + this->TokenHere() + " out of range in " + what + this->AtLine());
  }
  if (integer)
  {
    return this->Fail("token " + this->TokenHere() + " where " + what +
      " (an integer) was expected" + this->AtLine());
  }
  return this->Fail("non-numeric token " + this->TokenHere() + " in " + what + this->AtLine());
}

bool OFFParser::ReadHeader()
{
  if (!this->S.SeekData())
  {
    return this->Fail(this->S.GetBegin() == this->S.GetEnd()
        ? "file is empty"
        : "file is empty (it holds only blank lines and comments, no OFF header)");
  }
  const std::string_view tok = this->S.Token();
  switch (ParseKeyword(tok, this->Keyword))
  {
    case KeywordStatus::Ok:
      break;
    case KeywordStatus::Homogeneous:
      return this->Fail("header " + Tokenizer::Printable(tok) +
        " (homogeneous 4D coordinates, 4OFF) is not supported" + this->AtLine());
    case KeywordStatus::NDimensional:
      return this->Fail("header " + Tokenizer::Printable(tok) +
        " (n-dimensional nOFF) is not supported" + this->AtLine());
    default:
      return this->Fail("not an OFF file: expected a header keyword [ST][C][N]OFF, found " +
        Tokenizer::Printable(tok) + this->AtLine());
  }
  this->S.SkipToken();
  this->S.SkipBlanks();
  if (!this->S.AtLineEnd() && this->S.Token() == "BINARY")
  {
    return this->Fail("binary OFF files are not supported (header '" + KeywordName(this->Keyword) +
      " BINARY'" + this->AtLine() + ")");
  }
  return true;
}

bool OFFParser::ReadCounts()
{
  // The counts follow the keyword on the same line or on the next data line.
  this->S.SkipBlanks();
  if (this->S.AtLineEnd())
  {
    this->S.NextLine();
    if (!this->S.SeekData())
    {
      return this->Fail("file ends after the header keyword; expected the vertex, face and "
                        "edge counts" +
        this->AtLine());
    }
  }
  long long counts[3] = { 0, 0, 0 };
  if (!this->ReadCountNumbers(counts))
  {
    return false;
  }
  this->S.SkipBlanks();
  if (!this->S.AtLineEnd())
  {
    return this->Fail(
      "unexpected token " + this->TokenHere() + " after the header counts" + this->AtLine());
  }
  this->NumberOfVertices = counts[0];
  this->NumberOfFaces = counts[1];
  this->S.NextLine();
  return this->CheckCountsFit();
}

// vertices faces [edges], none negative.
bool OFFParser::ReadCountNumbers(long long counts[3])
{
  static const char* const names[3] = { "vertex count", "face count", "edge count" };
  for (int k = 0; k < 3; ++k)
  {
    const Tokenizer::Status st = this->S.ReadInt(counts[k]);
    if (st == Tokenizer::END_OF_LINE)
    {
      if (k == 2)
      {
        return true; // the edge count is optional
      }
      return this->Fail("header counts incomplete: expected vertex, face and edge counts, found " +
        std::to_string(k) + " number(s)" + this->AtLine());
    }
    if (st != Tokenizer::OK)
    {
      return this->NumberError(st, std::string("the header ") + names[k], true);
    }
    if (counts[k] < 0)
    {
      return this->Fail(
        std::string("negative ") + names[k] + " " + std::to_string(counts[k]) + this->AtLine());
    }
  }
  return true;
}

// Refuse counts the rest of the file cannot hold before allocating anything:
// a vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 2
// (even an invalid "0\n", so that the parser can name it), and the last line
// may lack its terminator. Within these bounds, memory stays a small multiple
// of the file size and truncation is reported, with its line, by the parser.
bool OFFParser::CheckCountsFit()
{
  const uint64_t avail = this->BytesLeft();
  const uint64_t nv = static_cast<uint64_t>(this->NumberOfVertices);
  const uint64_t nf = static_cast<uint64_t>(this->NumberOfFaces);
  if (nv > avail / 6 || nf > avail / 2 || 6 * nv + 2 * nf > avail)
  {
    std::ostringstream msg;
    msg << "header declares " << nv << " vertices and " << nf << " faces, more than the "
        << (avail - 1) << " bytes after the header can possibly hold; the file is truncated "
        << "or its header is wrong";
    return this->Fail(msg.str());
  }
  const uint64_t idMax = static_cast<uint64_t>(std::numeric_limits<vtkIdType>::max());
  if (nv > idMax / 4 || nf > idMax / 4)
  {
    return this->Fail("vertex or face count too large for vtkIdType");
  }
  return true;
}

// Progress is the fraction of the file consumed.
bool OFFParser::Report()
{
  if (this->Progress && this->TotalBytes > 0)
  {
    const double frac =
      static_cast<double>(this->S.GetPosition() - this->S.GetBegin()) / this->TotalBytes;
    this->Progress->UpdateProgress(std::min(1.0, frac));
    if (this->Progress->GetAbortExecute())
    {
      this->Aborted = true;
      return this->Fail("reading aborted");
    }
  }
  return true;
}

bool OFFParser::ReadVertices(OFFMesh& mesh)
{
  const vtkIdType nv = static_cast<vtkIdType>(this->NumberOfVertices);
  mesh.Points = vtkSmartPointer<vtkPoints>::New();
  mesh.Points->SetDataTypeToDouble();
  mesh.Points->SetNumberOfPoints(nv);
  double* x =
    nv > 0 ? vtkDoubleArray::FastDownCast(mesh.Points->GetData())->GetPointer(0) : nullptr;

  // Values expected after x y z: normals (3), colour (1, 3 or 4: as many as
  // there are on the line), texture coordinates (2).
  const int minExtra = (this->Keyword.Normals ? 3 : 0) + (this->Keyword.Colors ? 1 : 0) +
    (this->Keyword.TextureCoords ? 2 : 0);
  const vtkIdType reportEvery = 1 << 16;
  for (vtkIdType i = 0; i < nv; ++i)
  {
    if (!this->S.SeekData())
    {
      return this->Fail("truncated vertex list: the header declares " + std::to_string(nv) +
        " vertices but the file ends after " + std::to_string(i) + " vertices, at line " +
        std::to_string(this->S.GetLine()));
    }
    if (!this->ReadVertex(i, x + 3 * i))
    {
      return false;
    }
    this->S.SkipBlanks();
    if ((minExtra > 0 || !this->S.AtLineEnd()) && !this->SkipVertexExtras(i, minExtra))
    {
      return false;
    }
    this->S.NextLine();
    if ((i + 1) % reportEvery == 0 && !this->Report())
    {
      return false;
    }
  }
  return true;
}

// x y z of vertex i.
bool OFFParser::ReadVertex(vtkIdType i, double* x)
{
  static const char* const axes[3] = { "x", "y", "z" };
  for (int k = 0; k < 3; ++k)
  {
    const Tokenizer::Status st = this->S.ReadDouble(x[k]);
    if (st == Tokenizer::END_OF_LINE)
    {
      return this->Fail("vertex " + std::to_string(i) + " has only " + std::to_string(k) +
        " of its 3 coordinates" + this->AtLine());
    }
    if (st != Tokenizer::OK)
    {
      return this->NumberError(
        st, std::string("coordinate ") + axes[k] + " of vertex " + std::to_string(i));
    }
  }
  return true;
}

// The values after x y z: numeric, at least as many as the keyword announces.
bool OFFParser::SkipVertexExtras(vtkIdType i, int minExtra)
{
  int extra = 0;
  double dummy;
  Tokenizer::Status st;
  while ((st = this->S.ReadDouble(dummy)) == Tokenizer::OK)
  {
    ++extra;
  }
  if (st != Tokenizer::END_OF_LINE)
  {
    return this->NumberError(st, "vertex " + std::to_string(i));
  }
  if (extra < minExtra)
  {
    return this->Fail(this->ExtrasMessage(i, extra, minExtra));
  }
  return true;
}

std::string OFFParser::ExtrasMessage(vtkIdType i, int extra, int minExtra) const
{
  return "vertex " + std::to_string(i) + " has " + std::to_string(extra) +
    " values after x y z, but a " + KeywordName(this->Keyword) + " file needs at least " +
    std::to_string(minExtra) + " (" + (this->Keyword.Normals ? "normal nx ny nz, " : "") +
    (this->Keyword.Colors ? "colour, " : "") +
    (this->Keyword.TextureCoords ? "texture s t, " : "") + "in that order)" + this->AtLine();
}

bool OFFParser::ReadFaces(OFFMesh& mesh)
{
  const vtkIdType nf = static_cast<vtkIdType>(this->NumberOfFaces);
  CellBuilder verts, lines, polys;
  // Sized for triangle meshes, and never beyond what the file can hold: a
  // triangle line takes at least 8 bytes ("3 0 1 2\n"), an index 2.
  const vtkIdType avail = static_cast<vtkIdType>(this->BytesLeft());
  polys.Offsets.Reserve(std::min<vtkIdType>(nf, avail / 8) + 1);
  polys.Connectivity.Reserve(std::min<vtkIdType>(3 * nf, avail / 2));
  const vtkIdType reportEvery = 1 << 16;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (!this->S.SeekData())
    {
      return this->Fail("truncated face list: the header declares " + std::to_string(nf) +
        " faces but the file ends after " + std::to_string(f) + " faces, at line " +
        std::to_string(this->S.GetLine()));
    }
    if (!this->ReadFace(f, verts, lines, polys) || !this->SkipFaceColor(f))
    {
      return false;
    }
    this->S.NextLine();
    if ((f + 1) % reportEvery == 0 && !this->Report())
    {
      return false;
    }
  }
  if (this->S.SeekData())
  {
    mesh.Warning =
      "ignoring data after the last face, from line " + std::to_string(this->S.GetLine());
  }
  mesh.Verts = verts.Build();
  mesh.Lines = lines.Build();
  mesh.Polys = polys.Build();
  return true;
}

// `n i0 ... i(n-1)` of face f, into the cells its size selects.
bool OFFParser::ReadFace(vtkIdType f, CellBuilder& verts, CellBuilder& lines, CellBuilder& polys)
{
  long long n = 0;
  Tokenizer::Status st = this->S.ReadInt(n);
  if (st != Tokenizer::OK)
  {
    return this->NumberError(st, "the vertex count of face " + std::to_string(f), true);
  }
  if (n < 1)
  {
    return this->Fail("face " + std::to_string(f) + " has an invalid vertex count " +
      std::to_string(n) + this->AtLine());
  }
  const long long nv = this->NumberOfVertices;
  CellBuilder& cells = n >= 3 ? polys : (n == 2 ? lines : verts);
  for (long long k = 0; k < n; ++k)
  {
    long long idx = 0;
    st = this->S.ReadInt(idx);
    if (st == Tokenizer::END_OF_LINE)
    {
      return this->Fail("truncated face " + std::to_string(f) + ": it lists " + std::to_string(k) +
        " of its " + std::to_string(n) + " vertex indices" + this->AtLine());
    }
    if (st != Tokenizer::OK)
    {
      return this->NumberError(
        st, "vertex index " + std::to_string(k) + " of face " + std::to_string(f), true);
    }
    if (idx < 0 || idx >= nv)
    {
      return this->Fail("face " + std::to_string(f) + ": vertex index " + std::to_string(idx) +
        " out of range [0, " + std::to_string(nv - 1) + "]" + this->AtLine());
    }
    cells.Connectivity.Push(static_cast<vtkIdType>(idx));
  }
  cells.Offsets.Push(cells.Connectivity.Size);
  ++cells.NumberOfCells;
  return true;
}

// Optional per-face colour: checked to be numeric, ignored.
bool OFFParser::SkipFaceColor(vtkIdType f)
{
  this->S.SkipBlanks();
  if (this->S.AtLineEnd())
  {
    return true;
  }
  double dummy;
  Tokenizer::Status st;
  while ((st = this->S.ReadDouble(dummy)) == Tokenizer::OK)
  {
  }
  if (st != Tokenizer::END_OF_LINE)
  {
    return this->NumberError(st, "the colour of face " + std::to_string(f));
  }
  return true;
}

//------------------------------------------------------------------------------
// Load and parse the file; false with error set (empty when aborted).
bool ReadMesh(const char* fileName, vtkAlgorithm* progress, OFFMesh& mesh, std::string& error)
{
  try
  {
    std::unique_ptr<char[]> buffer;
    size_t size = 0;
    if (!LoadFile(fileName, buffer, size, error))
    {
      return false;
    }
    OFFParser parser(buffer.get(), buffer.get() + size, progress);
    if (!parser.Parse(mesh))
    {
      error = parser.WasAborted() ? std::string() : parser.Error;
      return false;
    }
    return true;
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory";
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  return false;
}

// Points and the non-empty cell arrays.
void FillOutput(vtkPolyData* output, const OFFMesh& mesh)
{
  output->SetPoints(mesh.Points);
  if (mesh.Verts->GetNumberOfCells() > 0)
  {
    output->SetVerts(mesh.Verts);
  }
  if (mesh.Lines->GetNumberOfCells() > 0)
  {
    output->SetLines(mesh.Lines);
  }
  if (mesh.Polys->GetNumberOfCells() > 0)
  {
    output->SetPolys(mesh.Polys);
  }
}

} // anonymous namespace

//------------------------------------------------------------------------------
vtkSlicemapOFFReader::vtkSlicemapOFFReader()
  : FileName(nullptr)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkSlicemapOFFReader::~vtkSlicemapOFFReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkSlicemapOFFReader::CanReadFile(const char* filename)
{
  if (!filename || !*filename)
  {
    return 0;
  }
  std::unique_ptr<char[]> buffer;
  size_t size = 0;
  std::string error;
  try
  {
    // The header is near the top; leading comments longer than this are not
    // looked through.
    if (!LoadFile(filename, buffer, size, error, 256 * 1024))
    {
      return 0;
    }
  }
  catch (...)
  {
    return 0;
  }
  const char* end = buffer.get() + size;
  Tokenizer s(Tokenizer::SkipBOM(buffer.get(), end), end);
  OFFKeyword kw;
  return AtSupportedKeyword(s, kw) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkSlicemapOFFReader::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** vtkNotUsed(inputVector), vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro(<< "No output vtkPolyData.");
    return 0;
  }
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "A FileName must be specified.");
    return 0;
  }
  // The whole mesh goes to piece 0; other pieces are empty.
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }

  OFFMesh mesh;
  std::string error;
  this->UpdateProgress(0.0);
  if (!ReadMesh(this->FileName, this, mesh, error))
  {
    if (error.empty())
    {
      vtkDebugMacro(<< "Reading " << this->FileName << " aborted.");
    }
    else
    {
      vtkErrorMacro(<< "Cannot read OFF file '" << this->FileName << "': " << error << ".");
    }
    output->Initialize();
    return 0;
  }
  if (!mesh.Warning.empty())
  {
    vtkWarningMacro(<< "OFF file '" << this->FileName << "': " << mesh.Warning << ".");
  }
  FillOutput(output, mesh);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSlicemapOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
