// Running gnuplot: a script (without terminal/output lines) is rendered to an
// SVG or PNG file, chosen by the file's extension (.svg -> svg, .png ->
// pngcairo). The image is written to a temporary file beside the target and
// renamed, so a failed run leaves no partial file.
#pragma once

#include <string>

namespace bristlebot::physical {

// UsageError for an unknown extension, an existing file without force, or a
// missing directory; std::runtime_error if gnuplot fails.
void check_plot_path(const std::string& path, bool force);
void render_gnuplot(const std::string& script, const std::string& path, bool force);

}  // namespace bristlebot::physical
