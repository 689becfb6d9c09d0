#pragma once
// The shape every refusal of a file takes: an IoError of one line that
// begins with the file's name.

#include <gtest/gtest.h>

#include <string>

#include "isc/core/exceptions.h"

namespace isc::test {

/// Expects read() to throw IoError "<path>: ...", on one line, holding
/// `part` (any text when empty).
template <typename Read>
void expect_refused(Read&& read, const std::string& path, const std::string& part = "") {
  try {
    read();
    ADD_FAILURE() << "no exception for " << path;
  } catch (const IoError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace isc::test
