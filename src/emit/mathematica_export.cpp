#include "emit/mathematica_export.h"

#include "emit/cpp_code.h"
#include "emit/formula_export.h"
#include "emit/wolfram_text.h"

#include <sstream>

namespace bristlebot {

using namespace GiNaC;

std::string mathematica_export(const Derivation& d) {
    const Model& m = *d.model;
    FormulaSyntax s;
    s.open_call = "[";
    s.close_call = "]";
    s.functions = {{"sin", "Sin"},      {"cos", "Cos"},   {"tan", "Tan"},  {"atan", "ArcTan"},
                   {"atan2", "ArcTan"}, {"exp", "Exp"},   {"log", "Log"},  {"abs", "Abs"},
                   {"sinh", "Sinh"},    {"cosh", "Cosh"}, {"tanh", "Tanh"}};
    s.sqrt = "Sqrt";
    s.pi = "Pi";
    s.atan2_x_first = true;
    s.symbol = wolfram_symbol;

    const std::string head = wolfram_symbol(cpp_namespace(d));
    const std::string eta = wolfram_symbol(m.small().get_name()), tau = wolfram_symbol(m.tau().get_name());
    std::ostringstream out;
    out << provenance_comment(d, "(* ", " *)", ", ", wolfram_comment_text);
    std::string names = "Symbolic parameters (model name -> Wolfram symbol):";
    const auto params = free_parameters(d);
    for (std::size_t i = 0; i < params.size(); ++i)
        names += (i ? ", " : " ") + params[i].name + " -> " + wolfram_symbol(params[i].name);
    if (params.empty()) names += " none";
    names += "; small parameter " + m.small().get_name() + " -> " + eta + ", " + m.tau().get_name() + " -> " + tau + ".";
    out << "(* " << wolfram_comment_text(names) << " *)\n"
        << "(* Regenerate with: " << wolfram_comment_text(regenerate_command(d, "--mathematica FILE.wl")) << " *)\n"
        << "(* Load with Get[\"FILE.wl\"]; " << head << "[\"" << example_coefficient_name(d) << "\"] is a coefficient. *)\n\n"
        << head << "Order = " << d.order << ";\n"
        << head << "Parameters = {";
    for (std::size_t i = 0; i < params.size(); ++i) out << (i ? ", " : "") << wolfram_symbol(params[i].name);
    out << "};\n";
    const auto entries = coefficient_entries(d);
    for (const auto& c : entries) out << head << "[" << wolfram_string(c.name) << "] = " << formula(c.value, s) << ";\n";

    using Kind = CoefficientEntry::Kind;
    for (const auto& name : d.series_names) {
        out << head << "Series[" << wolfram_string(name) << "] = ";
        bool first = true;
        for (const auto& c : entries) {
            if (c.kind != Kind::Series || c.series != name) continue;
            const std::string trig =
                c.k == 0 ? "" : std::string(c.cosine ? "*Cos[" : "*Sin[") + std::to_string(c.k) + "*" + tau + "]";
            const std::string power = c.j == 0 ? "" : eta + "^" + std::to_string(c.j) + "*";
            out << (first ? "" : " + ") << power << head << "[" << wolfram_string(c.name) << "]" << trig;
            first = false;
        }
        out << (first ? "0" : "") << ";\n";
    }
    auto list = [&](const std::string& wl, const std::string& stem, std::size_t n) {
        out << head << wl << " = {";
        for (std::size_t j = 0; j < n; ++j) out << (j ? ", " : "") << head << "[\"" << stem << j << "\"]";
        out << "};\n";
    };
    list("MeanVelocity", "mean_velocity_", d.mean_velocity.size());
    list("ForcingAmplitude", "forcing_amplitude_", d.forcing_amplitude.size());
    list("EtaOfR0", "eta_of_r0_", d.eta_of_r0.size());
    list("OmegaInv", "omega_inv_", d.omega_inv.size());
    // A resonant model's unknown constants: HEADConstant["omega"] = {c_0, c_1, ...}.
    for (const auto& c : m.constants()) {
        out << head << "Constant[" << wolfram_string(c.name) << "] = {";
        for (std::size_t j = 0; j < d.constants.at(c.name).size(); ++j)
            out << (j ? ", " : "") << head << "[" << wolfram_string("constant_" + c.name + "_" + std::to_string(j))
                << "]";
        out << "};\n";
    }
    return out.str();
}

}  // namespace bristlebot
