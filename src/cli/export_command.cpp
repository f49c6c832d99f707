// bristlebot export: write the derivation as a LaTeX document or as C++ code.
#include "cli/command.h"
#include "emit/cpp_code.h"
#include "emit/latex_document.h"
#include "emit/paper_errata.h"

#include <filesystem>
#include <iostream>

namespace bristlebot::cli {

namespace {

struct ExportOptions {
    std::string order = "4";
    std::string at;
    std::string model = "bristlebot";
    std::string latex, cpp, format;
    std::string basename;
    bool force = false;
    bool yes = false;
};

}  // namespace

Runner add_export_command(CLI::App& app) {
    auto o = std::make_shared<ExportOptions>();
    app.add_option("--order,-K", o->order, "Expansion order K (non-negative integer)")->default_str("4");
    app.add_option("--at", o->at, "Parameter values NAME=VALUE,... (as for derive); left-out parameters stay symbolic");
    app.add_option("--model", o->model, "Model file, or a name under derivations/")->default_str("bristlebot");
    app.add_option("--latex", o->latex, "Write a standalone LaTeX document to FILE ('-' for stdout)");
    app.add_option("--cpp", o->cpp, "Write C++ code (BASENAME.h, BASENAME.cpp) into directory DIR");
    app.add_option("--basename", o->basename, "File stem of the C++ files (default bristlebot_order<K>)");
    app.add_option("--format", o->format, "Output format for --output-style use: latex or cpp (optional check)");
    app.add_flag("--force", o->force, "Overwrite existing files");
    app.add_flag("--yes", o->yes, "Run even if the request is estimated to take longer than the limit (README, Limits)");
    return [o]() {
        if (!o->format.empty() && o->format != "latex" && o->format != "cpp")
            throw UsageError("unknown export format '" + o->format + "' (expected latex or cpp)");
        if (o->latex.empty() && o->cpp.empty()) throw UsageError("export needs --latex FILE or --cpp DIR");
        if (!o->format.empty() && ((o->format == "latex" && o->latex.empty()) || (o->format == "cpp" && o->cpp.empty())))
            throw UsageError("--format " + o->format + " needs --" + o->format);
        namespace fs = std::filesystem;
        const int order = parse_order(o->order);
        const std::string stem = o->basename.empty() ? "bristlebot_order" + std::to_string(order) : o->basename;
        // A file stem, not a path: the files stay inside the --cpp directory.
        if (stem.empty() || stem[0] == '.' || stem.size() > 100 ||
            stem.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") != std::string::npos)
            throw UsageError("--basename must be a file stem of letters, digits, '_', '-' and '.' (not starting with '.'; got '" +
                             excerpt(stem) + "')");
        fs::path header, source;
        if (!o->cpp.empty()) {
            const fs::path dir(o->cpp);
            std::error_code ec;
            if (!fs::is_directory(dir, ec)) {
                if (fs::exists(dir, ec)) throw UsageError("--cpp " + o->cpp + " is not a directory");
                if (!fs::create_directories(dir, ec) || ec)
                    throw UsageError("cannot create directory " + o->cpp + ": " + ec.message());
            }
            header = dir / (stem + ".h");
            source = dir / (stem + ".cpp");
        }
        check_output_paths({{"--cpp (header)", header.string()}, {"--cpp (source)", source.string()}, {"--latex", o->latex}},
                           o->force);
        auto model = load_model(o->model);
        DerivationOptions opts;
        opts.order = order;
        const ParameterPoint point = ParameterPoint::parse(o->at, *model);
        check_cost("export --order " + std::to_string(order) + (point.all_numeric() ? "" : " with symbolic parameters"),
                   estimated_derive_seconds(opts, point.all_numeric()), o->yes);
        OrderProgress progress;
        progress.attach(opts);
        const Derivation d = derive(model, point, opts);
        if (!o->cpp.empty()) {
            const CppCode code = cpp_code(d, stem);
            write_output_file(header.string(), code.header, o->force);
            write_output_file(source.string(), code.source, o->force);
            std::cerr << "wrote " << header.string() << " and " << source.string() << "\n";
        }
        if (!o->latex.empty()) {
            write_output_file(o->latex, latex_document(d, paper_errata(*d.model)), o->force);
            if (o->latex != "-") std::cerr << "wrote " << o->latex << "\n";
        }
        return 0;
    };
}

}  // namespace bristlebot::cli
