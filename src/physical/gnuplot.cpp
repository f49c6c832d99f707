#include "physical/gnuplot.h"

#include "emit/output_file.h"

#include "model/parameter_point.h"  // UsageError

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace bristlebot::physical {

namespace fs = std::filesystem;

namespace {
std::string terminal_for(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext == ".svg") return "set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'";
    if (ext == ".png") return "set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14' background rgb 'white'";
    throw UsageError("--plot file must end in .svg or .png (got '" + path + "')");
}
}  // namespace

void check_plot_path(const std::string& path, bool force) {
    terminal_for(path);
    check_output_path(path, force);
}

void render_gnuplot(const std::string& script, const std::string& path, bool force) {
    check_plot_path(path, force);
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::path tmp = dir / ("." + target.filename().string() + ".tmp");
    std::string quoted = tmp.string();
    for (std::size_t p = 0; (p = quoted.find('\'', p)) != std::string::npos; p += 2) quoted.insert(p, "'");
    FILE* gp = popen("gnuplot 2>&1", "w");
    if (!gp) throw std::runtime_error("cannot run gnuplot (is it installed?)");
    const std::string full = terminal_for(path) + "\nset output '" + quoted + "'\n" + script + "\nunset output\n";
    std::fwrite(full.data(), 1, full.size(), gp);
    const int status = pclose(gp);
    std::error_code ec;
    if (status != 0 || !fs::exists(tmp) || fs::file_size(tmp) == 0) {
        fs::remove(tmp, ec);
        throw std::runtime_error("gnuplot failed to write " + path + " (exit status " + std::to_string(status) + ")");
    }
    fs::rename(tmp, target, ec);
    if (ec) throw UsageError("cannot write " + path + ": " + ec.message());
}

}  // namespace bristlebot::physical
