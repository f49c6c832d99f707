// bristlebot: derive, export and verify perturbation series of the
// bristle-bot model (and of other models written as .model files).
#include "cli/command.h"
#include "base/errors.h"
#include "base/user_text.h"
#include "emit/output_file.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <map>

namespace {
// An option given an empty value (--json "", --model "") would otherwise be
// taken as "not given" and silently ignored. --at "" stays: no values.
void refuse_empty_values(const CLI::App& command) {
    for (const CLI::Option* opt : command.get_options()) {
        if (opt->get_expected_min() == 0 || opt->count() == 0 || opt->get_name() == "--at") continue;
        for (const std::string& value : opt->results())
            if (value.empty()) throw bristlebot::UsageError(opt->get_name() + " needs a value (got an empty string)");
    }
}
}  // namespace

int main(int argc, char** argv) {
    using namespace bristlebot;
    CLI::App app{
        "bristlebot: a symbolic-numeric perturbation engine. Derives the periodic solution of a model file\n"
        "(--model; default: the bristle-bot of Cicconofri & DeSimone) as a power series in the model's small\n"
        "parameter by harmonic balance, exports it (LaTeX, C++, sympy, Wolfram, MATLAB), and verifies it\n"
        "against direct numerical integration. Models: derivations/*.model and docs/models.md.",
        "bristlebot"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "bristlebot 0.1.0");
    std::map<CLI::App*, cli::Runner> runners;
    auto add = [&](const char* name, const char* help, cli::Runner (*make)(CLI::App&)) {
        CLI::App* sub = app.add_subcommand(name, help);
        runners[sub] = make(*sub);
    };
    add("derive", "Expand the model to order K and print or write the series (JSON).", cli::add_derive_command);
    add("export",
        "Write the series to order K as a LaTeX document (--latex), C++ code (--cpp), a sympy module (--sympy), "
        "Wolfram definitions (--mathematica) or MATLAB/Octave functions (--matlab).",
        cli::add_export_command);
    add("verify",
        "Check the series against direct numerical integration: observed convergence orders, reversal, Floquet "
        "multipliers.",
        cli::add_verify_command);
    add("sweep",
        "A physical robot (SI units): mean speed against motor frequency from the series and, with --simulate, the "
        "dimensional model; CSV and plots.",
        cli::add_sweep_command);
    add("radius",
        "Estimate the radius of convergence in the small parameter (root test, Domb-Sykes, Pade poles) at a numeric "
        "point.",
        cli::add_radius_command);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "bristlebot: error: " << message_line(e.what()) << " (see bristlebot --help)\n";
        return 2;
    }
    // The one place where failures become exit codes (src/base/errors.h).
    try {
        for (auto& [sub, run] : runners)
            if (sub->parsed()) {
                refuse_empty_values(*sub);
                const int status = run();
                finish_stdout();  // a buffered write that failed (a full disk) is an error, not status 0
                return status;
            }
    } catch (const InternalError& e) {
        std::cerr << "bristlebot: internal error (a bug; please report it): " << message_line(e.what()) << "\n";
        return 3;
    } catch (const Error& e) {
        // User text in a message (a path, a name, a title) may hold line ends
        // and control bytes, or be thousands of characters long: one line.
        std::cerr << "bristlebot: error: " << message_line(e.what()) << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "bristlebot: error: out of memory\n";
        return 2;
    } catch (const std::exception& e) {
        // Exceptions of the libraries (GiNaC, CLN, the standard library) that
        // no layer translated: still one line and status 2, never a crash.
        std::cerr << "bristlebot: error: " << message_line(e.what()) << "\n";
        return 2;
    }
    return 0;
}
