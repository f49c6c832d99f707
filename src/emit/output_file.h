// Output files: the checks every command makes before a (possibly long)
// computation, so that bad paths fail first, with one error line.
#pragma once

#include <string>

namespace bristlebot {

// UsageError unless path can be written: an existing file needs force and
// its directory must exist; "-" (standard output) always passes.
void check_output_path(const std::string& path, bool force);

}  // namespace bristlebot
