// bristlebot export: write the derivation as a LaTeX document, as C++ code, or
// as formulas for sympy, Wolfram Language and MATLAB/Octave.
#include "app/application.h"
#include "app/request_point.h"
#include "cli/command.h"
#include "emit/cpp_code.h"
#include "emit/latex_document.h"
#include "emit/mathematica_export.h"
#include "emit/matlab_export.h"
#include "emit/sympy_export.h"

#include <filesystem>
#include <iostream>
#include <map>

namespace bristlebot::cli {

namespace {

struct ExportOptions {
    std::string order = "4";
    std::string at;
    std::string model = "bristlebot";
    std::string latex, cpp, format;
    std::string basename;
    std::string sympy, mathematica, matlab;  // formulas for other systems
    bool force = false;
    bool yes = false;
    bool symbolic = false;
};

}  // namespace

Runner add_export_command(CLI::App& app) {
    auto o = std::make_shared<ExportOptions>();
    app.add_option("--order,-K", o->order, "Expansion order K (non-negative integer)")->type_name("INT")->default_str("4");
    app.add_option("--at", o->at,
                   "Parameter values NAME=VALUE,... (as for derive); left-out parameters stay symbolic. Default if "
                   "omitted: the model's example point, if it declares one");
    // `--at xi=2 --at lambda=1/2` is `--at xi=2,lambda=1/2`.
    app.get_option("--at")->multi_option_policy(CLI::MultiOptionPolicy::Join)->delimiter(',');
    app.add_flag("--symbolic", o->symbolic, "Every parameter symbolic, even for a model with an example point");
    app.add_option("--model", o->model, "Model file, or a name under derivations/")->default_str("bristlebot");
    app.add_option("--latex", o->latex, "Write a standalone LaTeX document to FILE ('-' for stdout)");
    app.add_option("--cpp", o->cpp, "Write C++ code (BASENAME.h, BASENAME.cpp) into directory DIR");
    app.add_option("--basename", o->basename, "File stem of the C++ files (default <model>_order<K>)");
    app.add_option("--format", o->format,
                   "A check for scripts: fail unless this output (latex, cpp, sympy, mathematica or matlab) is requested");
    app.add_option("--sympy", o->sympy, "Write a Python module of exact sympy expressions to FILE.py ('-' for stdout)");
    app.add_option("--mathematica", o->mathematica, "Write Wolfram Language definitions to FILE.wl ('-' for stdout)");
    app.add_option("--matlab", o->matlab,
                   "Write vectorized MATLAB/Octave functions (<model>_order<K>_*.m) into directory DIR");
    app.add_flag("--force", o->force, "Overwrite existing files");
    app.add_flag("--yes", o->yes,
                 "Run even if the request is estimated to take longer than the limit (README, Limits)");
    return [o]() {
        const std::map<std::string, const std::string*> formats = {{"latex", &o->latex},
                                                                   {"cpp", &o->cpp},
                                                                   {"sympy", &o->sympy},
                                                                   {"mathematica", &o->mathematica},
                                                                   {"matlab", &o->matlab}};
        if (!o->format.empty() && !formats.count(o->format))
            throw UsageError("unknown export format '" + excerpt(o->format) +
                             "' (expected latex, cpp, sympy, mathematica or matlab)");
        if (o->latex.empty() && o->cpp.empty() && o->sympy.empty() && o->mathematica.empty() && o->matlab.empty())
            throw UsageError(
                "export needs --latex FILE or --cpp DIR (or --sympy FILE.py, --mathematica FILE.wl, --matlab DIR)");
        if (!o->format.empty() && formats.at(o->format)->empty())
            throw UsageError("--format " + o->format + " needs --" + o->format);
        namespace fs = std::filesystem;
        const int order = parse_order(o->order);
        auto model = load_model(o->model);
        // The model's applications (`errata NAME`), checked before any work.
        const app::ModelAnnotations annotations = app::annotations(*model);
        // The default stem is named after the model, like the namespace.
        const std::string stem = o->basename.empty() ? cpp_default_basename(*model, order) : o->basename;
        // A file stem, not a path: the files stay inside the --cpp directory.
        if (stem.empty() || stem[0] == '.' || stem.size() > 100 ||
            stem.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") !=
                std::string::npos)
            throw UsageError(
                "--basename must be a file stem of letters, digits, '_', '-' and '.' (not starting with '.'; got '" +
                excerpt(stem) + "')");
        // The output directories (--cpp, --matlab), created if missing and
        // removed again if the export fails before it is done.
        OutputDirectory cpp_dir, matlab_dir;
        fs::path header, source;
        if (!o->cpp.empty()) {
            cpp_dir = OutputDirectory("--cpp", o->cpp);
            const fs::path dir(o->cpp);
            header = dir / (stem + ".h");
            source = dir / (stem + ".cpp");
        }
        std::vector<NamedOutput> outputs{{"--cpp (header)", header.string()},
                                         {"--cpp (source)", source.string()},
                                         {"--latex", o->latex},
                                         {"--sympy", o->sympy},
                                         {"--mathematica", o->mathematica}};
        std::vector<fs::path> matlab_files;
        if (!o->matlab.empty()) {
            matlab_dir = OutputDirectory("--matlab", o->matlab);
            const fs::path dir(o->matlab);
            for (const auto& name : matlab_file_names(*model, order)) matlab_files.push_back(dir / name);
            for (const auto& p : matlab_files) outputs.push_back({"--matlab", p.string()});
        }
        check_output_paths(outputs, o->force);
        DerivationOptions opts;
        opts.order = order;
        const ParameterPoint point = app::derivation_point(*model, o->at, o->symbolic, app::kCommandLine);
        check_cost("export --order " + std::to_string(order) + (point.all_numeric() ? "" : " with symbolic parameters"),
                   estimated_derive_seconds(*model, opts, point.all_numeric()), o->yes);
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
            write_output_file(o->latex, latex_document(d, annotations.latex), o->force);
            if (o->latex != "-") std::cerr << "wrote " << o->latex << "\n";
        }
        // --- formulas for other systems ---
        if (!o->sympy.empty()) {
            write_output_file(o->sympy, sympy_export(d), o->force);
            if (o->sympy != "-") std::cerr << "wrote " << o->sympy << "\n";
        }
        if (!o->mathematica.empty()) {
            write_output_file(o->mathematica, mathematica_export(d), o->force);
            if (o->mathematica != "-") std::cerr << "wrote " << o->mathematica << "\n";
        }
        if (!o->matlab.empty()) {
            const auto files = matlab_export(d);
            for (std::size_t i = 0; i < files.size(); ++i)
                write_output_file(matlab_files[i].string(), files[i].second, o->force);
            std::cerr << "wrote " << files.size() << " MATLAB files into " << o->matlab << "\n";
        }
        cpp_dir.commit();
        matlab_dir.commit();
        return 0;
    };
}

}  // namespace bristlebot::cli
