// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSlicemapOFFTokenizer.h"

#include <algorithm>    // for std::min
#include <charconv>     // for std::from_chars
#include <cstdlib>      // for std::strtod
#include <cstring>      // for std::memcmp
#include <limits>       // for std::numeric_limits
#include <system_error> // for std::errc
#if defined(__has_include)
#if __has_include(<version>)
#include <version> // for __cpp_lib_to_chars
#endif
#endif

namespace
{
bool IsInfinite(double v)
{
  return v == std::numeric_limits<double>::infinity() ||
    v == -std::numeric_limits<double>::infinity();
}
}

//------------------------------------------------------------------------------
const char* vtkSlicemapOFFTokenizer::SkipPlus(bool beforeDot) const
{
  const char* s = this->P;
  if (*s == '+' && s + 1 != this->End && (IsDigit(s[1]) || (beforeDot && s[1] == '.')))
  {
    ++s;
  }
  return s;
}

//------------------------------------------------------------------------------
vtkSlicemapOFFTokenizer::Status vtkSlicemapOFFTokenizer::ParseInt(long long& value)
{
  const char* s = this->SkipPlus(false);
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

#if defined(__cpp_lib_to_chars)
//------------------------------------------------------------------------------
vtkSlicemapOFFTokenizer::Status vtkSlicemapOFFTokenizer::ParseDouble(
  const char* s, double& value, const char*& next) const
{
  const std::from_chars_result r = std::from_chars(s, this->End, value);
  if (r.ptr == s || !this->IsDelimiter(r.ptr))
  {
    return BAD_TOKEN;
  }
  if (r.ec == std::errc::result_out_of_range)
  {
    // Overflow is an error; underflow reads as the nearest representable
    // value (0 or a denormal), as strtod gives.
    const std::string token(s, r.ptr);
    const double v = std::strtod(token.c_str(), nullptr);
    if (IsInfinite(v))
    {
      return OUT_OF_RANGE;
    }
    value = v;
  }
  else if (r.ec != std::errc())
  {
    return BAD_TOKEN;
  }
  next = r.ptr;
  return OK;
}
#else
//------------------------------------------------------------------------------
// Fallback for standard libraries without floating-point from_chars: strtod
// stops at the first delimiter, the buffer being NUL terminated.
vtkSlicemapOFFTokenizer::Status vtkSlicemapOFFTokenizer::ParseDouble(
  const char* s, double& value, const char*& next) const
{
  char* e = nullptr;
  const double v = std::strtod(s, &e);
  if (e == s || !this->IsDelimiter(e))
  {
    return BAD_TOKEN;
  }
  const std::string_view token(s, static_cast<std::size_t>(e - s));
  if (IsInfinite(v) && token.find_first_of("iI") == std::string_view::npos)
  {
    return OUT_OF_RANGE; // an overflow, not a spelled-out infinity
  }
  value = v;
  next = e;
  return OK;
}
#endif

//------------------------------------------------------------------------------
std::string vtkSlicemapOFFTokenizer::Printable(std::string_view token)
{
  std::string s;
  const std::size_t n = std::min<std::size_t>(token.size(), 32);
  for (std::size_t i = 0; i < n; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > n)
  {
    s += "...";
  }
  return "'" + s + "'";
}

//------------------------------------------------------------------------------
const char* vtkSlicemapOFFTokenizer::SkipBOM(const char* begin, const char* end)
{
  if (end - begin >= 3 && std::memcmp(begin, "\xEF\xBB\xBF", 3) == 0)
  {
    return begin + 3;
  }
  return begin;
}
