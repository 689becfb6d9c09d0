#pragma once

#include <string>

namespace isc::cli {

/// The git commit this binary was built from ("4108713f0e2a", followed by
/// " with uncommitted changes" when the work tree differed), or "" when it
/// was not built from a git checkout.
std::string build_commit();

}  // namespace isc::cli
