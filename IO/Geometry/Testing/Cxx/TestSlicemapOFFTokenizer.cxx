// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// The OFF reader's tokenizer on its own: integers and doubles (signs, exponents,
// overflow, underflow, nan/inf, tokens that are not numbers), comments, every
// line end, blank and comment lines, line numbers, the position after an error,
// quoting of tokens in messages and the UTF-8 byte order mark.
#include "vtkSlicemapOFFTokenizer.h"

#include "SlicemapIOTestChecks.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace
{
using Tokenizer = vtkSlicemapOFFTokenizer;
SlicemapIOTest::Checks Check;

// A tokenizer over a copy of text that outlives it (std::string is NUL terminated).
struct Buffer
{
  explicit Buffer(const std::string& text)
    : Text(text)
    , S(this->Text.data(), this->Text.data() + this->Text.size())
  {
  }
  std::string Text;
  Tokenizer S;
};

const char* StatusName(Tokenizer::Status st)
{
  static const char* const names[] = { "OK", "END_OF_LINE", "BAD_TOKEN", "OUT_OF_RANGE" };
  return names[st];
}

void ExpectInts(const std::string& text, const std::vector<long long>& values)
{
  Buffer b(text);
  for (long long want : values)
  {
    long long v = -12345;
    const Tokenizer::Status st = b.S.ReadInt(v);
    Check(st == Tokenizer::OK && v == want,
      "'" + text + "': " + StatusName(st) + " " + std::to_string(v) + ", want " +
        std::to_string(want));
  }
  long long v = 0;
  Check(b.S.ReadInt(v) == Tokenizer::END_OF_LINE, "'" + text + "' ends after its integers");
}

// One token that is refused with `want`; the position stays on it.
void ExpectIntError(const std::string& text, Tokenizer::Status want)
{
  Buffer b(text);
  long long v = 0;
  const Tokenizer::Status st = b.S.ReadInt(v);
  Check(st == want, "integer '" + text + "': " + StatusName(st) + ", want " + StatusName(want));
  b.S.SkipBlanks();
  Check(b.S.GetPosition() == b.S.GetBegin() + b.Text.find_first_not_of(' '),
    "integer '" + text + "': the position stays on the refused token");
}

void ExpectDouble(const std::string& text, double want)
{
  Buffer b(text);
  double v = -12345;
  const Tokenizer::Status st = b.S.ReadDouble(v);
  const bool same = std::isnan(want) ? std::isnan(v) : v == want;
  Check(st == Tokenizer::OK && same,
    "double '" + text + "': " + StatusName(st) + " " + std::to_string(v));
  Check(b.S.ReadDouble(v) == Tokenizer::END_OF_LINE, "'" + text + "' is one token");
}

void ExpectDoubleError(const std::string& text, Tokenizer::Status want)
{
  Buffer b(text);
  double v = 0;
  const Tokenizer::Status st = b.S.ReadDouble(v);
  Check(st == want, "double '" + text + "': " + StatusName(st) + ", want " + StatusName(want));
  b.S.SkipBlanks();
  Check(b.S.Token() == text.substr(text.find_first_not_of(' ')),
    "double '" + text + "': Token() quotes the refused token");
}

void TestIntegers()
{
  ExpectInts("0 7 42", { 0, 7, 42 });
  ExpectInts("\t 007\v+5\f-3  ", { 7, 5, -3 });
  ExpectInts("123456789012345678 9223372036854775807",
    { 123456789012345678LL, std::numeric_limits<long long>::max() });
  ExpectInts("-9223372036854775808", { std::numeric_limits<long long>::min() });
  ExpectInts("12", { 12 }); // the last token, no line end after it
  ExpectIntError("9223372036854775808", Tokenizer::OUT_OF_RANGE);
  ExpectIntError("99999999999999999999999", Tokenizer::OUT_OF_RANGE);
  for (const char* bad : { "1.5", "1e3", "12a", "0x10", "+-1", "+", "-", "a1", " ." })
  {
    ExpectIntError(bad, Tokenizer::BAD_TOKEN);
  }
}

void TestDoubles()
{
  ExpectDouble("1.5", 1.5);
  ExpectDouble("-2.25e-3", -2.25e-3);
  ExpectDouble("+.5", 0.5);
  ExpectDouble("+3", 3.0);
  ExpectDouble("1E2", 100.0);
  ExpectDouble("0.1", 0.1);    // correctly rounded, whatever the locale
  ExpectDouble("1e-400", 0.0); // underflow reads as 0, as strtod gives
  ExpectDouble("-0", -0.0);
  ExpectDouble("nan", std::numeric_limits<double>::quiet_NaN());
  ExpectDouble("inf", std::numeric_limits<double>::infinity());
  ExpectDouble("-infinity", -std::numeric_limits<double>::infinity());
  ExpectDouble("1.7976931348623157e308", std::numeric_limits<double>::max());
  ExpectDoubleError("1e999", Tokenizer::OUT_OF_RANGE);
  ExpectDoubleError("-1e999", Tokenizer::OUT_OF_RANGE);
  for (const char* bad : { "x", "1.2.3", "1,5", "--1", "+-1", ".", "e5", "1e", "0x1p3q", "  1f" })
  {
    ExpectDoubleError(bad, Tokenizer::BAD_TOKEN);
  }
  Buffer denormal("4.9e-324");
  double v = 0;
  Check(denormal.S.ReadDouble(v) == Tokenizer::OK && v > 0 && v < 1e-323,
    "the smallest denormal reads as itself");
}

void TestCommentsAndLines()
{
  // '#' ends a token and the line's tokens, wherever it is.
  Buffer b("1 # two 3\n4#5\n#only a comment\n\n  \t\n6");
  long long v = 0;
  Check(b.S.ReadInt(v) == Tokenizer::OK && v == 1, "token before a comment");
  Check(b.S.ReadInt(v) == Tokenizer::END_OF_LINE, "a comment ends the line");
  b.S.NextLine();
  Check(b.S.ReadInt(v) == Tokenizer::OK && v == 4, "token touching a comment");
  Check(b.S.ReadInt(v) == Tokenizer::END_OF_LINE, "touching comment ends the line");
  b.S.NextLine();
  Check(b.S.GetLine() == 3, "line 3 after two line ends");
  Check(b.S.SeekData() && b.S.GetLine() == 6, "SeekData skips comment, empty and blank lines");
  Check(b.S.Token() == "6", "SeekData stops on the token");
  Check(b.S.ReadInt(v) == Tokenizer::OK && v == 6, "the last token, no line end");
  Check(!b.S.SeekData(), "SeekData is false at the end");
  b.S.NextLine();
  Check(b.S.GetLine() == 6 && b.S.GetPosition() == b.S.GetEnd(), "NextLine at the end stays");

  // LF, CRLF and a lone CR each end one line; CR LF is one line end, LF CR two.
  Buffer ends("a\nb\r\nc\rd\n\re");
  for (const char* want : { "a", "b", "c", "d" })
  {
    Check(ends.S.SeekData() && ends.S.Token() == want, std::string("token ") + want);
    ends.S.NextLine();
  }
  Check(ends.S.SeekData() && ends.S.Token() == "e" && ends.S.GetLine() == 6,
    "LF CR is two line ends: 'e' on line 6, found line " + std::to_string(ends.S.GetLine()));

  Buffer tokens("OFF\tBINARY#x");
  Check(tokens.S.SeekData() && tokens.S.Token() == "OFF", "Token() stops at a tab");
  tokens.S.SkipToken();
  tokens.S.SkipBlanks();
  Check(tokens.S.Token() == "BINARY", "Token() stops at '#'");
  tokens.S.SkipToken();
  Check(tokens.S.AtLineEnd() && tokens.S.Token().empty(), "at '#': line end, empty token");

  Buffer empty("");
  long long none = 0;
  double noneD = 0;
  Check(!empty.S.SeekData() && empty.S.Token().empty(), "empty buffer: no data, no token");
  Check(empty.S.ReadInt(none) == Tokenizer::END_OF_LINE &&
      empty.S.ReadDouble(noneD) == Tokenizer::END_OF_LINE,
    "empty buffer: reads end the line");
}

void TestHelpers()
{
  Check(Tokenizer::Printable("OFF") == "'OFF'", "Printable quotes");
  Check(Tokenizer::Printable(std::string("a\0\x01\xff"
                                         "b",
          5)) == "'a???b'",
    "Printable shows unprintable bytes as '?': " +
      Tokenizer::Printable(std::string("a\0\x01\xff"
                                       "b",
        5)));
  const std::string longToken(40, 'x');
  Check(Tokenizer::Printable(longToken) == "'" + std::string(32, 'x') + "...'",
    "Printable truncates to 32 characters");
  Check(Tokenizer::Printable("") == "''", "Printable of nothing");

  const std::string bom = "\xEF\xBB\xBFOFF";
  Check(Tokenizer::SkipBOM(bom.data(), bom.data() + bom.size()) == bom.data() + 3,
    "SkipBOM skips a UTF-8 byte order mark");
  const std::string plain = "OFF";
  Check(Tokenizer::SkipBOM(plain.data(), plain.data() + plain.size()) == plain.data(),
    "SkipBOM leaves other text");
  const std::string cut = "\xEF\xBB";
  Check(Tokenizer::SkipBOM(cut.data(), cut.data() + cut.size()) == cut.data(),
    "SkipBOM leaves a partial mark");

  // A buffer that ends inside a longer string: tokens stop at the end given.
  const std::string text = "12345";
  Tokenizer s(text.data(), text.data() + 2);
  long long v = 0;
  Check(s.ReadInt(v) == Tokenizer::OK && v == 12, "the end bounds the token: " + std::to_string(v));
}
}

int TestSlicemapOFFTokenizer(int, char*[])
{
  TestIntegers();
  TestDoubles();
  TestCommentsAndLines();
  TestHelpers();
  return Check.Report();
}
