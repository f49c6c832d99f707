// Running gnuplot: a script (without terminal/output lines) is rendered to an
// SVG or PNG file, chosen by the file's extension (.svg -> svg, .png ->
// pngcairo). gnuplot draws into a private temporary directory, its
// diagnostics never reach standard output; the image is then written with
// the one output writer (emit/output_file.h), so a failed run leaves no
// partial file and a device or FIFO is written in place.
#pragma once

#include <string>

namespace bristlebot::physical {

// UsageError for an unknown extension, an existing file without force, or a
// missing directory; UsageError if gnuplot fails or cannot run.
void check_plot_path(const std::string& path, bool force);
void render_gnuplot(const std::string& script, const std::string& path, bool force);

}  // namespace bristlebot::physical
