// SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
// SPDX-License-Identifier: BSD-3-Clause
// Checks for IO/Geometry's tests: each failed check is kept and all are
// printed at the end, with the test's exit code.
#ifndef SlicemapIOTestChecks_h
#define SlicemapIOTestChecks_h

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace SlicemapIOTest
{
class Checks
{
public:
  // Record `what` as failed unless `ok`; return ok.
  bool operator()(bool ok, const std::string& what)
  {
    if (!ok)
    {
      this->Failed.push_back(what);
    }
    return ok;
  }

  // Print the failed checks; EXIT_SUCCESS when there are none.
  int Report() const
  {
    for (const std::string& what : this->Failed)
    {
      std::cerr << "FAILED: " << what << "\n";
    }
    if (!this->Failed.empty())
    {
      std::cerr << this->Failed.size() << " check(s) failed\n";
    }
    return this->Failed.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
  }

private:
  std::vector<std::string> Failed;
};
}

#endif
