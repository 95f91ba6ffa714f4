// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSlicemapOFFTokenizer
 * @brief   Line-oriented tokenizer of ASCII OFF files over an in-memory buffer
 *          (private to IOSlicemapGeometry: used by vtkSlicemapOFFReader).
 *
 * Lines end at LF, CRLF or a lone CR; `#` starts a comment that runs to the
 * end of the line and ends any token before it. Blanks are space, tab, `\v`
 * and `\f`. Numbers are read without the C locale's help (std::from_chars),
 * so `1.5` reads the same whatever the process locale is.
 *
 * A read either consumes a whole token and returns OK, or leaves the
 * position on the offending token (so that Token() can quote it in an error
 * message) and says why: END_OF_LINE (no more tokens on this line),
 * BAD_TOKEN (not a number of the requested kind, including `1.5` or `12a`
 * where an integer is wanted), OUT_OF_RANGE (a number too large for the
 * type; a double that underflows reads as 0 or a denormal, as strtod gives).
 * A leading `+` is accepted before a digit (and before `.` for doubles);
 * `nan`, `inf` and `infinity` read as doubles, so that the consumer can
 * report non-finite coordinates itself.
 *
 * The per-token and per-line paths are inline (they run once for every
 * number of a file of millions of faces); signs, long numbers, doubles'
 * conversion and errors are in the .cxx.
 *
 * @warning The buffer must stay alive while the tokenizer is used, and be
 * followed by a NUL byte where std::from_chars lacks floating-point support
 * (the strtod fallback stops there).
 *
 * @sa vtkSlicemapOFFReader
 */
#ifndef vtkSlicemapOFFTokenizer_h
#define vtkSlicemapOFFTokenizer_h

#include "vtkIOSlicemapGeometryModule.h" // for export macro

#include <cstddef>     // for std::size_t
#include <string>      // for std::string
#include <string_view> // for std::string_view

class VTKIOSLICEMAPGEOMETRY_EXPORT vtkSlicemapOFFTokenizer
{
public:
  enum Status
  {
    OK,
    END_OF_LINE, ///< no more tokens on this line
    BAD_TOKEN,   ///< the token is not a number of the requested kind
    OUT_OF_RANGE ///< the token is a number too large for the requested type
  };

  /**
   * Tokenize [begin, end); the position starts at begin, on line 1.
   */
  vtkSlicemapOFFTokenizer(const char* begin, const char* end)
    : Begin(begin)
    , P(begin)
    , End(end)
  {
  }

  static bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }
  static bool IsDigit(char c) { return c >= '0' && c <= '9'; }

  /**
   * True when q ends a token: the end of the buffer, a blank, a line end or `#`.
   */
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

  /**
   * True when the current line has no more tokens (call after SkipBlanks()).
   */
  bool AtLineEnd() const
  {
    return this->P == this->End || *this->P == '\n' || *this->P == '\r' || *this->P == '#';
  }

  /**
   * Skip the rest of the current line (its comment included) and its terminator.
   */
  void NextLine()
  {
    while (this->P != this->End && *this->P != '\n' && *this->P != '\r')
    {
      ++this->P;
    }
    if (this->P == this->End)
    {
      return;
    }
    if (*this->P == '\r' && this->P + 1 != this->End && *(this->P + 1) == '\n')
    {
      ++this->P; // CRLF
    }
    ++this->P;
    ++this->Line;
  }

  /**
   * Skip blank and comment lines: leave the position on the first token of
   * the next line that has one (possibly the current line). False at the
   * end of the buffer.
   */
  bool SeekData()
  {
    for (;;)
    {
      this->SkipBlanks();
      if (this->P == this->End)
      {
        return false;
      }
      if (!this->AtLineEnd())
      {
        return true;
      }
      this->NextLine();
    }
  }

  /**
   * The token at the position (call after SkipBlanks()); empty at a line end.
   */
  std::string_view Token() const
  {
    const char* q = this->P;
    while (!this->IsDelimiter(q))
    {
      ++q;
    }
    return std::string_view(this->P, static_cast<std::size_t>(q - this->P));
  }

  void SkipToken() { this->P += this->Token().size(); }

  ///@{
  /**
   * Read the next token of the current line as a number (see the class
   * description for the statuses). The position moves past it on OK only.
   */
  Status ReadInt(long long& value)
  {
    this->SkipBlanks();
    if (this->AtLineEnd())
    {
      return END_OF_LINE;
    }
    // Fast path, inline: a short unsigned integer (every face index).
    const char* q = this->P;
    long long v = 0;
    for (int digits = 0; q != this->End && digits < 18 && IsDigit(*q); ++q, ++digits)
    {
      v = 10 * v + static_cast<long long>(*q - '0');
    }
    if (q != this->P && this->IsDelimiter(q))
    {
      value = v;
      this->P = q;
      return OK;
    }
    return this->ParseInt(value);
  }
  Status ReadDouble(double& value)
  {
    this->SkipBlanks();
    if (this->AtLineEnd())
    {
      return END_OF_LINE;
    }
    const char* next = nullptr;
    const Status status = this->ParseDouble(this->SkipPlus(true), value, next);
    if (status == OK)
    {
      this->P = next;
    }
    return status;
  }
  ///@}

  ///@{
  /**
   * The buffer's bounds, the current position and its line (1-based).
   */
  const char* GetBegin() const { return this->Begin; }
  const char* GetEnd() const { return this->End; }
  const char* GetPosition() const { return this->P; }
  long long GetLine() const { return this->Line; }
  ///@}

  /**
   * A token as it can be quoted in an error message: in single quotes, at
   * most 32 characters followed by `...`, anything unprintable shown as `?`.
   */
  static std::string Printable(std::string_view token);

  /**
   * begin, or past a UTF-8 byte order mark that starts [begin, end).
   */
  static const char* SkipBOM(const char* begin, const char* end);

private:
  // ReadInt past its fast path: signs, long numbers, errors.
  Status ParseInt(long long& value);
  // Past a '+' that precedes a digit (or '.', for doubles): from_chars takes none.
  const char* SkipPlus(bool beforeDot) const;
  // Parse the double that starts at s; on OK, next is past it.
  Status ParseDouble(const char* s, double& value, const char*& next) const;

  const char* Begin;
  const char* P;
  const char* End;
  long long Line = 1;
};

#endif
