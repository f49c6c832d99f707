#include "emit/matlab_export.h"

#include "emit/cpp_code.h"
#include "emit/formula_export.h"
#include "emit/matlab_text.h"

#include <sstream>

namespace bristlebot {

using namespace GiNaC;

namespace {

FormulaSyntax matlab_syntax() {
    FormulaSyntax s;
    s.times = " .* ";
    s.divide = " ./ ";
    s.power = ".^";
    s.symbol = matlab_identifier;
    return s;
}

std::string header(const Derivation& d, const std::string& what) {
    std::ostringstream out;
    out << "% " << matlab_comment_text(what) << "\n" << provenance_comment(d, "% ", "", ",\n% ", matlab_comment_text);
    out << "% Regenerate with: " << matlab_comment_text(regenerate_command(d, "--matlab DIR")) << "\n";
    return out.str();
}

}  // namespace

std::vector<std::string> matlab_file_names(const Model& model, int order) {
    const std::string stem = cpp_default_basename(model, order);
    std::vector<std::string> names = {stem + "_coefficients.m", stem + "_series.m"};
    // A model without `velocity` has no mean-velocity function (it would return zeros).
    if (model.velocity()) names.push_back(stem + "_mean_velocity.m");
    if (!model.constants().empty()) names.push_back(stem + "_constant.m");  // a resonant model's constants
    return names;
}

std::vector<std::pair<std::string, std::string>> matlab_export(const Derivation& d) {
    const std::string stem = cpp_default_basename(*d.model, d.order);
    const std::vector<std::string> names = matlab_file_names(*d.model, d.order);
    const FormulaSyntax syntax = matlab_syntax();
    const auto params = free_parameters(d);
    const auto entries = coefficient_entries(d);
    std::vector<std::pair<std::string, std::string>> files;

    std::ostringstream c;
    c << "function c = " << stem << "_coefficients(p)\n"
      << header(d, "c = " + stem + "_coefficients(p): every coefficient, elementwise in the parameters.");
    std::string fields = "p has the fields";
    for (const auto& q : params) fields += " " + matlab_field_name(q.name);
    if (params.empty()) fields += " (none: pass struct())";
    c << "% " << matlab_comment_text(fields) << ", arrays of one size or scalars.\n";
    for (const auto& q : params) c << matlab_identifier(q.name) << " = p." << matlab_field_name(q.name) << ";\n";
    // Constant coefficients take the parameters' shape too.
    c << "one = " << (params.empty() ? std::string("1") : "ones(size(" + matlab_identifier(params.front().name) + "))")
      << ";\n";
    for (const auto& e : entries)
        c << "c." << matlab_field_name(e.name) << " = (" << formula(e.value, syntax) << ") .* one;\n";
    c << "end\n";
    files.push_back({names[0], c.str()});

    using Kind = CoefficientEntry::Kind;
    std::ostringstream s;
    s << "function x = " << stem << "_series(c, f, eta, tau)\n"
      << header(d, "x = " + stem + "_series(c, f, eta, tau): sum_{j<=" + std::to_string(d.order) +
                       "} eta^j f_j(tau) of series f (a name), c from " + stem + "_coefficients.")
      << "switch f\n";
    for (const auto& name : d.series_names) {
        s << "  case " << matlab_string(name) << "\n    x = 0 .* eta .* tau;\n";
        for (const auto& e : entries) {
            if (e.kind != Kind::Series || e.series != name) continue;
            s << "    x = x + eta.^" << e.j << " .* c." << matlab_field_name(e.name);
            if (e.k > 0) s << " .* " << (e.cosine ? "cos(" : "sin(") << e.k << " .* tau)";
            s << ";\n";
        }
    }
    s << "  otherwise\n    error('" << stem << "_series: no series %s', f);\nend\nend\n";
    files.push_back({names[1], s.str()});

    if (d.model->velocity()) {
        std::ostringstream v;
        v << "function v = " << stem << "_mean_velocity(c, eta)\n"
          << header(d, "v = " + stem + "_mean_velocity(c, eta): sum_j eta^j <v_j>, the mean-velocity series.")
          << "v = 0 .* eta;\n";
        for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
            v << "v = v + eta.^" << j << " .* c.mean_velocity_" << j << ";\n";
        v << "end\n";
        files.push_back({stem + "_mean_velocity.m", v.str()});
    }

    if (!d.model->constants().empty()) {
        std::ostringstream k;
        k << "function v = " << stem << "_constant(c, name, eta)\n"
          << header(d, "v = " + stem + "_constant(c, name, eta): sum_{j<=" + std::to_string(d.order) +
                           "} eta^j c_j of the unknown constant name, c from " + stem + "_coefficients.")
          << "switch name\n";
        for (const auto& cd : d.model->constants()) {
            k << "  case " << matlab_string(cd.name) << "\n    v = 0 .* eta;\n";
            for (const auto& e : entries) {
                if (e.kind != Kind::Constant || e.series != cd.name) continue;
                k << "    v = v + eta.^" << e.j << " .* c." << matlab_field_name(e.name) << ";\n";
            }
        }
        k << "  otherwise\n    error('" << stem << "_constant: no constant %s', name);\nend\nend\n";
        files.push_back({stem + "_constant.m", k.str()});
    }
    return files;
}

}  // namespace bristlebot
