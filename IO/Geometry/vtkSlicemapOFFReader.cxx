#include "vtkSlicemapOFFReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>    // for std::min, std::max
#include <charconv>     // for std::from_chars
#include <cstdint>      // for uint64_t
#include <cstdlib>      // for std::strtod
#include <cstring>      // for std::memcmp
#include <filesystem>   // for file status and size
#include <fstream>      // for std::ifstream
#include <limits>       // for std::numeric_limits
#include <memory>       // for std::unique_ptr
#include <new>          // for std::bad_alloc
#include <sstream>      // for std::ostringstream
#include <string>       // for std::string
#include <string_view>  // for std::string_view
#include <system_error> // for std::errc, std::error_code
#if defined(__has_include)
#if __has_include(<version>)
#include <version> // for __cpp_lib_to_chars
#endif
#endif

vtkStandardNewMacro(vtkSlicemapOFFReader);

namespace
{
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
  Homogeneous,    // 4OFF
  NDimensional,   // nOFF
  NotOFF
};

KeywordStatus ParseKeyword(std::string_view tok, OFFKeyword& kw)
{
  kw = OFFKeyword();
  for (;;)
  {
    if (!kw.TextureCoords && tok.size() >= 2 && tok[0] == 'S' && tok[1] == 'T')
    {
      kw.TextureCoords = true;
      tok.remove_prefix(2);
    }
    else if (!kw.Colors && !tok.empty() && tok[0] == 'C')
    {
      kw.Colors = true;
      tok.remove_prefix(1);
    }
    else if (!kw.Normals && !tok.empty() && tok[0] == 'N')
    {
      kw.Normals = true;
      tok.remove_prefix(1);
    }
    else
    {
      break;
    }
  }
  if (tok == "OFF")
  {
    return KeywordStatus::Ok;
  }
  if (tok.size() > 3 && tok.substr(tok.size() - 3) == "OFF")
  {
    std::string_view rest = tok.substr(0, tok.size() - 3);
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
  std::string s;
  if (kw.TextureCoords)
  {
    s += "ST";
  }
  if (kw.Colors)
  {
    s += "C";
  }
  if (kw.Normals)
  {
    s += "N";
  }
  return s + "OFF";
}

// A token as it can be quoted in an error message: at most 32 characters,
// anything unprintable shown as '?'.
std::string Printable(std::string_view tok)
{
  std::string s;
  const size_t n = std::min<size_t>(tok.size(), 32);
  for (size_t i = 0; i < n; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (tok.size() > n)
  {
    s += "...";
  }
  return "'" + s + "'";
}

//------------------------------------------------------------------------------
// Line-oriented tokenizer over an in-memory buffer. Lines end at LF, CRLF or a
// lone CR; '#' starts a comment running to the end of the line. The buffer
// must be followed by a NUL byte (only needed by the strtod fallbacks).
class Scanner
{
public:
  enum Status
  {
    OK,
    END_OF_LINE, // no more tokens on this line
    BAD_TOKEN,   // token is not a number of the requested kind
    OUT_OF_RANGE // token is a number too large for the requested type
  };

  Scanner(const char* begin, const char* end)
    : Begin(begin)
    , P(begin)
    , End(end)
  {
  }

  static bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
  bool IsDelimiter(const char* q) const
  {
    return q == this->End || IsBlank(*q) || *q == '\n' || *q == '\r' || *q == '#';
  }

  void SkipBlanks()
  {
    while (this->P != this->End && IsBlank(*this->P))
    {
      ++this->P;
    }
  }

  // True when the current line has no more tokens (P must be past blanks).
  bool AtLineEnd() const
  {
    return this->P == this->End || *this->P == '\n' || *this->P == '\r' || *this->P == '#';
  }

  // Skip the rest of the current line (comment included) and its terminator.
  void NextLine()
  {
    while (this->P != this->End && *this->P != '\n' && *this->P != '\r')
    {
      ++this->P;
    }
    if (this->P != this->End)
    {
      if (*this->P == '\r')
      {
        ++this->P;
        if (this->P != this->End && *this->P == '\n')
        {
          ++this->P;
        }
      }
      else
      {
        ++this->P;
      }
      ++this->Line;
    }
  }

  // Skip blank and comment lines: leaves P on the first token of the next line
  // that has one (possibly the current line). False at the end of the buffer.
  bool SeekData()
  {
    for (;;)
    {
      this->SkipBlanks();
      if (this->P == this->End)
      {
        return false;
      }
      const char c = *this->P;
      if (c == '\n' || c == '\r' || c == '#')
      {
        this->NextLine();
        continue;
      }
      return true;
    }
  }

  // The token at P (P must be past blanks).
  std::string_view Token() const
  {
    const char* q = this->P;
    while (!this->IsDelimiter(q))
    {
      ++q;
    }
    return std::string_view(this->P, static_cast<size_t>(q - this->P));
  }

  void SkipToken() { this->P += this->Token().size(); }

  Status ReadInt(long long& value)
  {
    this->SkipBlanks();
    if (this->AtLineEnd())
    {
      return END_OF_LINE;
    }
    // Fast path: a short unsigned integer (every face index).
    const char* q = this->P;
    long long v = 0;
    for (int digits = 0; q != this->End && digits < 18; ++q, ++digits)
    {
      const unsigned d = static_cast<unsigned>(*q) - static_cast<unsigned>('0');
      if (d > 9)
      {
        break;
      }
      v = 10 * v + static_cast<long long>(d);
    }
    if (q != this->P && this->IsDelimiter(q))
    {
      value = v;
      this->P = q;
      return OK;
    }
    const char* s = this->P;
    if (*s == '+' && s + 1 != this->End && *(s + 1) >= '0' && *(s + 1) <= '9')
    {
      ++s;
    }
    const std::from_chars_result r = std::from_chars(s, this->End, value);
    if (r.ptr == s || !this->IsDelimiter(r.ptr))
    {
      return BAD_TOKEN;
    }
    if (r.ec == std::errc::result_out_of_range)
    {
      return OUT_OF_RANGE;
    }
    if (r.ec != std::errc())
    {
      return BAD_TOKEN;
    }
    this->P = r.ptr;
    return OK;
  }

  Status ReadDouble(double& value)
  {
    this->SkipBlanks();
    if (this->AtLineEnd())
    {
      return END_OF_LINE;
    }
    const char* s = this->P;
    if (*s == '+' && s + 1 != this->End && ((*(s + 1) >= '0' && *(s + 1) <= '9') || *(s + 1) == '.'))
    {
      ++s;
    }
#if defined(__cpp_lib_to_chars)
    const std::from_chars_result r = std::from_chars(s, this->End, value);
    if (r.ptr == s || !this->IsDelimiter(r.ptr))
    {
      return BAD_TOKEN;
    }
    if (r.ec == std::errc::result_out_of_range)
    {
      // Overflow is an error; underflow reads as the nearest representable
      // value (0 or a denormal), as strtod gives.
      const std::string tok(s, r.ptr);
      const double v = std::strtod(tok.c_str(), nullptr);
      if (v == std::numeric_limits<double>::infinity() ||
        v == -std::numeric_limits<double>::infinity())
      {
        return OUT_OF_RANGE;
      }
      value = v;
    }
    else if (r.ec != std::errc())
    {
      return BAD_TOKEN;
    }
    this->P = r.ptr;
    return OK;
#else
    // Fallback for standard libraries without floating-point from_chars.
    // strtod stops at the first delimiter; the buffer is NUL terminated.
    char* e = nullptr;
    const double v = std::strtod(s, &e);
    if (e == s || !this->IsDelimiter(e))
    {
      return BAD_TOKEN;
    }
    if (v == std::numeric_limits<double>::infinity() ||
      v == -std::numeric_limits<double>::infinity())
    {
      const std::string_view tok(s, static_cast<size_t>(e - s));
      if (tok.find_first_of("iI") == std::string_view::npos)
      {
        return OUT_OF_RANGE;
      }
    }
    value = v;
    this->P = e;
    return OK;
#endif
  }

  const char* Begin;
  const char* P;
  const char* End;
  long long Line = 1;
};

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

// Reads whole files into memory. Returns false with a message on failure.
bool LoadFile(const char* fileName, std::unique_ptr<char[]>& buffer, size_t& size,
  std::string& error, size_t maxBytes = std::numeric_limits<size_t>::max())
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path path(fileName);
  const fs::file_status st = fs::status(path, ec);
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
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in)
  {
    error = "cannot open the file for reading";
    return false;
  }
  if (!fs::is_regular_file(st))
  {
    // A pipe or device: size unknown, read until its end.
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

// Skip a UTF-8 byte order mark.
const char* SkipBOM(const char* begin, const char* end)
{
  if (end - begin >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0)
  {
    return begin + 3;
  }
  return begin;
}

//------------------------------------------------------------------------------
class OFFParser
{
public:
  OFFParser(const char* begin, const char* end, vtkAlgorithm* progress)
    : S(SkipBOM(begin, end), end)
    , Progress(progress)
    , TotalBytes(static_cast<double>(end - begin))
  {
  }

  bool Parse(OFFMesh& mesh);

  std::string Error;

private:
  bool Fail(const std::string& msg)
  {
    this->Error = msg;
    return false;
  }
  std::string AtLine() const { return " at line " + std::to_string(this->S.Line); }
  std::string TokenHere()
  {
    this->S.SkipBlanks();
    return Printable(this->S.Token());
  }
  bool NumberError(Scanner::Status st, const std::string& what, bool integer = false);
  bool ReadHeader();
  bool ReadCounts();
  bool ReadVertices(OFFMesh& mesh);
  bool ReadFaces(OFFMesh& mesh);
  bool Report();

  Scanner S;
  vtkAlgorithm* Progress;
  double TotalBytes;
  OFFKeyword Keyword;
  long long NumberOfVertices = 0;
  long long NumberOfFaces = 0;
  bool Aborted = false;

public:
  bool WasAborted() const { return this->Aborted; }
};

bool OFFParser::NumberError(Scanner::Status st, const std::string& what, bool integer)
{
  if (st == Scanner::OUT_OF_RANGE)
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
    return this->Fail(this->S.Begin == this->S.End
        ? "file is empty"
        : "file is empty (it holds only blank lines and comments, no OFF header)");
  }
  const std::string_view tok = this->S.Token();
  switch (ParseKeyword(tok, this->Keyword))
  {
    case KeywordStatus::Ok:
      break;
    case KeywordStatus::Homogeneous:
      return this->Fail("header " + Printable(tok) +
        " (homogeneous 4D coordinates, 4OFF) is not supported" + this->AtLine());
    case KeywordStatus::NDimensional:
      return this->Fail(
        "header " + Printable(tok) + " (n-dimensional nOFF) is not supported" + this->AtLine());
    default:
      return this->Fail("not an OFF file: expected a header keyword [ST][C][N]OFF, found " +
        Printable(tok) + this->AtLine());
  }
  this->S.SkipToken();
  this->S.SkipBlanks();
  if (!this->S.AtLineEnd() && this->S.Token() == "BINARY")
  {
    return this->Fail("binary OFF files are not supported (header '" +
      KeywordName(this->Keyword) + " BINARY'" + this->AtLine() + ")");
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
  static const char* const names[3] = { "vertex count", "face count", "edge count" };
  for (int k = 0; k < 3; ++k)
  {
    const Scanner::Status st = this->S.ReadInt(counts[k]);
    if (st == Scanner::END_OF_LINE)
    {
      if (k == 2)
      {
        break; // the edge count is optional
      }
      return this->Fail("header counts incomplete: expected vertex, face and edge counts, found " +
        std::to_string(k) + " number(s)" + this->AtLine());
    }
    if (st != Scanner::OK)
    {
      return this->NumberError(st, std::string("the header ") + names[k], true);
    }
    if (counts[k] < 0)
    {
      return this->Fail(
        std::string("negative ") + names[k] + " " + std::to_string(counts[k]) + this->AtLine());
    }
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

  // Refuse counts the rest of the file cannot hold before allocating anything:
  // a vertex line takes at least 6 bytes ("0 0 0\n"), a face line at least 2
  // (even an invalid "0\n", so that the parser can name it), and the last line
  // may lack its terminator. Within these bounds, memory stays a small
  // multiple of the file size and truncation is reported, with its line, by
  // the parser.
  const uint64_t avail = static_cast<uint64_t>(this->S.End - this->S.P) + 1;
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
    const double frac = static_cast<double>(this->S.P - this->S.Begin) / this->TotalBytes;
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
  double* x = nv > 0 ? vtkDoubleArray::FastDownCast(mesh.Points->GetData())->GetPointer(0) : nullptr;

  // Values expected after x y z: normals (3), colour (1, 3 or 4: as many as
  // there are on the line), texture coordinates (2).
  const int minExtra = (this->Keyword.Normals ? 3 : 0) + (this->Keyword.Colors ? 1 : 0) +
    (this->Keyword.TextureCoords ? 2 : 0);
  static const char* const axes[3] = { "x", "y", "z" };
  const vtkIdType reportEvery = 1 << 16;

  for (vtkIdType i = 0; i < nv; ++i)
  {
    if (!this->S.SeekData())
    {
      return this->Fail("truncated vertex list: the header declares " + std::to_string(nv) +
        " vertices but the file ends after " + std::to_string(i) + " vertices, at line " +
        std::to_string(this->S.Line));
    }
    for (int k = 0; k < 3; ++k)
    {
      const Scanner::Status st = this->S.ReadDouble(x[3 * i + k]);
      if (st == Scanner::END_OF_LINE)
      {
        return this->Fail("vertex " + std::to_string(i) + " has only " + std::to_string(k) +
          " of its 3 coordinates" + this->AtLine());
      }
      if (st != Scanner::OK)
      {
        return this->NumberError(
          st, std::string("coordinate ") + axes[k] + " of vertex " + std::to_string(i));
      }
    }
    this->S.SkipBlanks();
    if (minExtra > 0 || !this->S.AtLineEnd())
    {
      int extra = 0;
      double dummy;
      Scanner::Status st;
      while ((st = this->S.ReadDouble(dummy)) == Scanner::OK)
      {
        ++extra;
      }
      if (st != Scanner::END_OF_LINE)
      {
        return this->NumberError(st, "vertex " + std::to_string(i));
      }
      if (extra < minExtra)
      {
        return this->Fail("vertex " + std::to_string(i) + " has " + std::to_string(extra) +
          " values after x y z, but a " + KeywordName(this->Keyword) + " file needs at least " +
          std::to_string(minExtra) + " (" + (this->Keyword.Normals ? "normal nx ny nz, " : "") +
          (this->Keyword.Colors ? "colour, " : "") +
          (this->Keyword.TextureCoords ? "texture s t, " : "") + "in that order)" +
          this->AtLine());
      }
    }
    this->S.NextLine();
    if ((i + 1) % reportEvery == 0 && !this->Report())
    {
      return false;
    }
  }
  return true;
}

bool OFFParser::ReadFaces(OFFMesh& mesh)
{
  const vtkIdType nv = static_cast<vtkIdType>(this->NumberOfVertices);
  const vtkIdType nf = static_cast<vtkIdType>(this->NumberOfFaces);
  CellBuilder verts, lines, polys;
  // Sized for triangle meshes, and never beyond what the file can hold: a
  // triangle line takes at least 8 bytes ("3 0 1 2\n"), an index 2.
  const vtkIdType avail = static_cast<vtkIdType>(this->S.End - this->S.P) + 1;
  polys.Offsets.Reserve(std::min<vtkIdType>(nf, avail / 8) + 1);
  polys.Connectivity.Reserve(std::min<vtkIdType>(3 * nf, avail / 2));
  const vtkIdType reportEvery = 1 << 16;

  for (vtkIdType f = 0; f < nf; ++f)
  {
    if (!this->S.SeekData())
    {
      return this->Fail("truncated face list: the header declares " + std::to_string(nf) +
        " faces but the file ends after " + std::to_string(f) + " faces, at line " +
        std::to_string(this->S.Line));
    }
    long long n = 0;
    Scanner::Status st = this->S.ReadInt(n);
    if (st != Scanner::OK)
    {
      return this->NumberError(st, "the vertex count of face " + std::to_string(f), true);
    }
    if (n < 1)
    {
      return this->Fail("face " + std::to_string(f) + " has an invalid vertex count " +
        std::to_string(n) + this->AtLine());
    }
    CellBuilder& cells = n >= 3 ? polys : (n == 2 ? lines : verts);
    for (long long k = 0; k < n; ++k)
    {
      long long idx = 0;
      st = this->S.ReadInt(idx);
      if (st == Scanner::END_OF_LINE)
      {
        return this->Fail("truncated face " + std::to_string(f) + ": it lists " +
          std::to_string(k) + " of its " + std::to_string(n) + " vertex indices" +
          this->AtLine());
      }
      if (st != Scanner::OK)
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

    // Optional per-face colour: checked to be numeric, ignored.
    this->S.SkipBlanks();
    if (!this->S.AtLineEnd())
    {
      double dummy;
      while ((st = this->S.ReadDouble(dummy)) == Scanner::OK)
      {
      }
      if (st != Scanner::END_OF_LINE)
      {
        return this->NumberError(st, "the colour of face " + std::to_string(f));
      }
    }
    this->S.NextLine();
    if ((f + 1) % reportEvery == 0 && !this->Report())
    {
      return false;
    }
  }

  if (this->S.SeekData())
  {
    mesh.Warning = "ignoring data after the last face, from line " + std::to_string(this->S.Line);
  }

  mesh.Verts = verts.Build();
  mesh.Lines = lines.Build();
  mesh.Polys = polys.Build();
  return true;
}

bool OFFParser::Parse(OFFMesh& mesh)
{
  return this->ReadHeader() && this->ReadCounts() && this->ReadVertices(mesh) &&
    this->ReadFaces(mesh);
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
  const char* begin = SkipBOM(buffer.get(), buffer.get() + size);
  Scanner s(begin, buffer.get() + size);
  if (!s.SeekData())
  {
    return 0;
  }
  OFFKeyword kw;
  if (ParseKeyword(s.Token(), kw) != KeywordStatus::Ok)
  {
    return 0;
  }
  s.SkipToken();
  s.SkipBlanks();
  if (!s.AtLineEnd() && s.Token() == "BINARY")
  {
    return 0;
  }
  return 1;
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

  std::string error;
  std::string warning;
  bool aborted = false;
  OFFMesh mesh;
  this->UpdateProgress(0.0);
  try
  {
    std::unique_ptr<char[]> buffer;
    size_t size = 0;
    if (LoadFile(this->FileName, buffer, size, error))
    {
      OFFParser parser(buffer.get(), buffer.get() + size, this);
      if (!parser.Parse(mesh))
      {
        error = parser.Error;
        aborted = parser.WasAborted();
      }
      warning = mesh.Warning;
    }
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory";
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }

  if (aborted)
  {
    vtkDebugMacro(<< "Reading " << this->FileName << " aborted.");
    output->Initialize();
    return 0;
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< "Cannot read OFF file '" << this->FileName << "': " << error << ".");
    output->Initialize();
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< "OFF file '" << this->FileName << "': " << warning << ".");
  }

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
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSlicemapOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
