#include "emit/sympy_export.h"

#include "emit/formula_export.h"
#include "emit/python_text.h"

#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

FormulaSyntax python_syntax() {
    FormulaSyntax s;
    s.power = "**";
    s.fraction = [](const numeric& n) {
        std::ostringstream o;
        o << "Rational(" << n.numer() << ", " << n.denom() << ")";
        return o.str();
    };
    s.functions["abs"] = "Abs";
    s.sum_call = "Add";
    s.symbol = python_identifier;
    return s;
}

// A sympy expression even when e is a bare number (a Python int would
// divide as a float).
std::string sympy_value(const ex& e, const FormulaSyntax& syntax) {
    if (is_a<numeric>(e)) {
        const numeric n = ex_to<numeric>(e);
        std::ostringstream o;
        if (n.is_integer())
            o << "Integer(" << n << ")";
        else
            o << "Rational(" << n.numer() << ", " << n.denom() << ")";
        return o.str();
    }
    return formula(e, syntax);
}

}  // namespace

std::string sympy_export(const Derivation& d) {
    const Model& m = *d.model;
    const FormulaSyntax syntax = python_syntax();
    const auto params = free_parameters(d);
    const std::string small = python_identifier(m.small().get_name()), tau = python_identifier(m.tau().get_name());
    std::ostringstream out;
    out << provenance_comment(d, "# ", "", ",\n# ", python_comment_text);
    out << "# Regenerate with: " << python_comment_text(regenerate_command(d, "--sympy FILE.py")) << "\n"
        << "# Every coefficient is exact (sympy Rational); import this module, e.g.\n"
        << "#   /usr/bin/python3 -c 'import FILE; print(FILE."
        << (d.mean_velocity.size() > 2 ? "mean_velocity[2]" : "coefficients[\"" + example_coefficient_name(d) + "\"]")
        << ")'\n"
        << "from sympy import Abs, Add, Integer, Rational, Symbol, atan, atan2, cos, cosh, exp, log, pi, sin, sinh, "
           "sqrt, tan, tanh\n\n"
        << "order = " << d.order << "\n"
        << small << " = Symbol(" << python_string_literal(m.small().get_name()) << ", real=True)\n"
        << tau << " = Symbol(" << python_string_literal(m.tau().get_name()) << ", real=True)\n"
        << "small = " << small << "\n";
    out << "# The parameters the derivation left symbolic.\n";
    for (const auto& p : params)
        out << python_identifier(p.name) << " = Symbol(" << python_string_literal(p.name) << ", "
            << (p.positive ? "positive" : "real")
            << "=True)\n";
    out << "parameters = {";
    for (std::size_t i = 0; i < params.size(); ++i)
        out << (i ? ", " : "") << python_string_literal(params[i].name) << ": " << python_identifier(params[i].name);
    out << "}\n\ncoefficients = {}\n";
    const auto entries = coefficient_entries(d);
    for (const auto& c : entries)
        out << "coefficients[" << python_string_literal(c.name) << "] = " << sympy_value(c.value, syntax) << "\n";

    out << "\n# series[f][(j, k)] = (coefficient of cos k tau, of sin k tau) in order j of f.\nseries = {";
    for (std::size_t i = 0; i < d.series_names.size(); ++i)
        out << (i ? ", " : "") << python_string_literal(d.series_names[i]) << ": {}";
    out << "}\n";
    using Kind = CoefficientEntry::Kind;
    for (const auto& c : entries)
        if (c.kind == Kind::Series && c.cosine) {
            const std::string sine = c.series + "_" + std::to_string(c.j) + "_sin_" + std::to_string(c.k);
            out << "series[" << python_string_literal(c.series) << "][(" << c.j << ", " << c.k << ")] = (coefficients["
                << python_string_literal(c.name) << "], "
                << (c.k > 0 ? "coefficients[" + python_string_literal(sine) + "]" : std::string("Integer(0)")) << ")\n";
        }
    auto list = [&](const std::string& name, const std::vector<ex>& values) {
        out << name << " = [";
        for (std::size_t j = 0; j < values.size(); ++j)
            out << (j ? ", " : "") << "coefficients['" << name << "_" << j << "']";
        out << "]\n";
    };
    list("mean_velocity", d.mean_velocity);
    list("forcing_amplitude", d.forcing_amplitude);
    list("eta_of_r0", d.eta_of_r0);
    list("omega_inv", d.omega_inv);
    out << "rho = coefficients['rho']\nphi = coefficients['phi']\n";
    // A resonant model's unknown constants: constants[NAME][j] = c_j.
    if (!m.constants().empty()) {
        out << "# constants[c][j]: coefficient of small^j of the unknown constant c.\nconstants = {";
        for (std::size_t i = 0; i < m.constants().size(); ++i) {
            const std::string& name = m.constants()[i].name;
            out << (i ? ", " : "") << python_string_literal(name) << ": [";
            for (std::size_t j = 0; j < d.constants.at(name).size(); ++j)
                out << (j ? ", " : "") << "coefficients["
                    << python_string_literal("constant_" + name + "_" + std::to_string(j)) << "]";
            out << "]";
        }
        out << "}\n";
    }
    out << "\n"
        << "def truncated(f):\n"
        << "    \"\"\"sum_{j<=order} small^j f_j(tau) of series f, as a sympy expression.\"\"\"\n"
        << "    return sum((small**j * (c * cos(k * " << tau << ") + s * sin(k * " << tau
        << ")) for (j, k), (c, s) in sorted(series[f].items())), Integer(0))\n";
    return out.str();
}

}  // namespace bristlebot
