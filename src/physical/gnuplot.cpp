#include "physical/gnuplot.h"

#include "base/errors.h"
#include "emit/gnuplot_text.h"
#include "emit/output_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bristlebot::physical {

namespace fs = std::filesystem;

namespace {
std::string terminal_for(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".svg")
        return "set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'";
    // A PNG is rendered with a named font file's family, DejaVu Sans (Debian's fonts-dejavu-core,
    // scripts/install-deps.sh), not 'Helvetica', which fontconfig maps to whatever a machine has:
    // with the same gnuplot, cairo, pango and font packages the PNG is the same bytes
    // (docs/figures/png-environment.txt, ctest docs.figures).
    if (ext == ".png")
        return "set terminal pngcairo size 1200,800 enhanced font 'DejaVu Sans,14' background rgb 'white'";
    throw UsageError("--plot file must end in .svg or .png (got '" + path + "')");
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// gnuplot's first diagnostic line, printable characters only, for the one error line.
std::string first_line(const std::string& text) {
    std::string line;
    for (char c : text) {
        if (c == '\n' && !line.empty()) break;
        if (c >= 0x20 && c < 0x7f) line += c;
        if (line.size() >= 120) break;
    }
    return line;
}

// A private directory for gnuplot's image and diagnostics, removed on scope exit.
struct ScratchDirectory {
    fs::path path;
    ScratchDirectory() {
        const char* env = std::getenv("TMPDIR");
        std::string pattern = (fs::path(env && *env ? env : "/tmp") / "bristlebot-plot.XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw UsageError("cannot create a temporary directory for gnuplot");
        path = pattern;
    }
    ~ScratchDirectory() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};
}  // namespace

void check_plot_path(const std::string& path, bool force) {
    terminal_for(path);
    check_output_path(path, force);
}

void render_gnuplot(const std::string& script, const std::string& path, bool force) {
    check_plot_path(path, force);
    // gnuplot writes into a private directory (its diagnostics into a file
    // there, never onto our stdout); the image then goes through the one
    // output writer, like every other output file.
    const ScratchDirectory scratch;
    const fs::path image = scratch.path / ("plot" + fs::path(path).extension().string());
    const fs::path log = scratch.path / "gnuplot.log";
    const std::string command = "gnuplot >" + quoted(log.string()) + " 2>&1";
    FILE* gp = popen(command.c_str(), "w");
    if (!gp) throw UsageError("cannot run gnuplot (is it installed?)");
    const std::string full = terminal_for(path) + "\nset output " + gnuplot_string(image.string()) + "\n" + script + "\nunset output\n";
    std::fwrite(full.data(), 1, full.size(), gp);
    const int status = pclose(gp);
    std::error_code ec;
    if (status != 0 || !fs::exists(image, ec) || fs::file_size(image, ec) == 0) {
        const std::string why = first_line(read_file(log));
        if (WIFEXITED(status) && WEXITSTATUS(status) == 127) throw UsageError("cannot run gnuplot (is it installed?)");
        throw UsageError("gnuplot failed to draw " + path + (why.empty() ? std::string() : ": " + why));
    }
    write_output_file(path, read_file(image), force);
}

}  // namespace bristlebot::physical
