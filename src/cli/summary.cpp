#include "cli/summary.h"

#include "app/application.h"
#include "app/request_point.h"
#include "emit/json_writer.h"
#include "model/canonical_print.h"

#include <iomanip>
#include <sstream>

namespace bristlebot::cli {

namespace {

// Longest exact value printed whole (a headline formula such as the
// transverse model's mean(w_2), 164 characters, fits).
constexpr std::size_t whole_up_to = 200;
// Orders of each unknown listed for a model without velocity.
constexpr int listed_orders = 6;

// The terms of e's numerator as written (a sum, or a number times a sum).
std::size_t numerator_terms(const GiNaC::ex& e) {
    const GiNaC::ex numerator = written_quotient(e).first;
    if (GiNaC::is_a<GiNaC::add>(numerator)) return numerator.nops();
    if (!GiNaC::is_a<GiNaC::mul>(numerator)) return 1;
    GiNaC::ex sum;
    std::size_t factors = 0;
    for (const GiNaC::ex& f : numerator)
        if (!GiNaC::is_a<GiNaC::numeric>(f)) sum = f, ++factors;
    return factors == 1 && GiNaC::is_a<GiNaC::add>(sum) ? sum.nops() : 1;
}

std::size_t digits_of(const GiNaC::numeric& n) {
    std::ostringstream text;
    text << GiNaC::abs(n);
    return text.str().size();
}

class Summary {
public:
    Summary(const Derivation& d, std::ostream& out)
        : d_(d),
          out_(out),
          floating_(d.ring.rfind("complex<double>", 0) == 0 || d.ring.rfind("cln-float", 0) == 0),
          values_(d.point.all_numeric()) {}

    // An exact expression as text: whole if short, else its size and where it is.
    std::string exact(const GiNaC::ex& e) const {
        const std::string s = exact_string(e);
        if (s.size() <= whole_up_to) return s;
        std::ostringstream text;
        // A rational times a short factor (r_j = q sqrt(541/832)): the rational's size and the factor.
        GiNaC::numeric q = 1;
        GiNaC::ex rest = 1;
        for (const GiNaC::ex& f : GiNaC::is_a<GiNaC::mul>(e) ? canonical_operands(e) : GiNaC::exvector{e}) {
            if (GiNaC::is_a<GiNaC::numeric>(f))
                q *= GiNaC::ex_to<GiNaC::numeric>(f);
            else
                rest *= f;
        }
        const std::string factor = rest == 1 ? "" : exact_string(rest);
        if (q.is_rational() && factor.size() <= 60) {
            text << "<a rational of " << digits_of(q.numer()) << "/" << digits_of(q.denom()) << " digits";
            if (factor.empty())
                text << "; whole in --json>";
            else
                text << ">*" << factor << " (whole in --json)";
        } else if (numerator_terms(e) > 1) {
            text << "<" << numerator_terms(e) << "-term numerator, " << s.size()
                 << " characters; whole in --json or export --latex>";
        } else {
            text << "<" << s.size() << " characters; whole in --json or export --latex>";
        }
        return text.str();
    }
    // A value for a table cell: exact (and its decimal value at a point), or
    // in a floating ring its value alone.
    std::string value(const GiNaC::ex& e) const {
        std::ostringstream text;
        if (floating_) {
            text << std::setprecision(12) << d_.value(e);
            return text.str();
        }
        text << exact(e);
        if (values_) text << "  = " << std::setprecision(12) << d_.value(e);
        return text.str();
    }
    void row(const std::string& label, const GiNaC::ex& e) const {
        out_ << "  " << std::left << std::setw(22) << label << value(e) << "\n";
    }
    // A section of values indexed by order: its header, then its nonzero rows,
    // or one line that they all vanish.
    void section(const std::string& header, const std::vector<GiNaC::ex>& values, const std::string& prefix,
                 const std::string& suffix) const {
        out_ << header << "\n";
        bool any = false;
        for (std::size_t j = 0; j < values.size(); ++j)
            if (!values[j].is_zero()) {
                row(prefix + std::to_string(j) + suffix, values[j]);
                any = true;
            }
        if (!any) out_ << "  all 0 through order " << d_.order << "\n";
    }

    // Each unknown's harmonics per order: "k: cos_k, sin_k" at a point (or
    // in a floating ring) as numbers, symbolically as sizes of the exact forms.
    void harmonics() const {
        const Model& m = *d_.model;
        out_ << "series     x_j(tau) = sum_k (cos_k cos k tau + sin_k sin k tau), per order (cos_k, sin_k):\n";
        for (const auto& f : m.functions()) {
            if (!f.unknown) continue;
            const auto& orders = d_.series.at(f.name);
            const int last = std::min<int>(d_.order, listed_orders);
            bool any = false;
            for (int j = 1; j <= last && j < static_cast<int>(orders.size()); ++j) {
                if (orders[static_cast<std::size_t>(j)].empty()) continue;
                any = true;
                std::ostringstream line;
                bool first = true;
                for (const Harmonic& h : orders[static_cast<std::size_t>(j)]) {
                    line << (first ? "" : "; ") << "k=" << h.k << ": ";
                    if (h.k == 0)
                        line << cell(h.cos);
                    else
                        line << cell(h.cos) << ", " << cell(h.sin);
                    first = false;
                }
                out_ << "  " << std::left << std::setw(22) << (f.name + "_" + std::to_string(j)) << line.str() << "\n";
            }
            if (!any) out_ << "  " << f.name << "_j = 0 for j = 1.." << last << "\n";
            if (d_.order > listed_orders)
                out_ << "  (" << f.name << "_j for j = " << listed_orders + 1 << ".." << d_.order
                     << ": --json or export --latex)\n";
        }
    }

private:
    // A compact cell: the exact form if short, else its decimal value at a
    // point (the value alone in a floating ring), else its size.
    std::string cell(const GiNaC::ex& e) const {
        std::ostringstream text;
        if (e.is_zero()) return "0";
        if (!floating_) {
            const std::string s = exact_string(e);
            if (s.size() <= 24) return s;
        }
        if (floating_ || values_) {
            text << std::setprecision(12) << d_.value(e);
            return text.str();
        }
        text << "<" << numerator_terms(e) << " terms>";
        return text.str();
    }

    const Derivation& d_;
    std::ostream& out_;
    bool floating_, values_;
};

}  // namespace

void print_summary(const Derivation& d, const ResidualReport* check, std::ostream& out) {
    const Model& m = *d.model;
    const app::TextNotation names = app::annotations(m).text;  // the application's names, if the model declares one
    const std::string eta = m.small().get_name();
    const Summary s(d, out);
    out << "model      " << m.name() << (m.title().empty() ? "" : ": " + m.title()) << "\n";
    out << "order      " << d.order << " in " << eta << " (coefficient ring: " << d.ring << ", " << std::fixed
        << std::setprecision(3) << d.seconds << " s)\n";
    out << std::defaultfloat;
    out << "parameters ";
    bool first = true;
    for (const auto& p : m.parameters()) {
        out << (first ? "" : ", ") << p.name << " = "
            << exact_string(GiNaC::ex(p.symbol).subs(d.point.substitutions()));
        first = false;
    }
    for (const auto& a : m.angles()) {
        out << ", " << a.tan_symbol.get_name() << " = "
            << exact_string(GiNaC::ex(a.tan_symbol).subs(d.point.substitutions()));
        // An angle given in radians: the exact results keep its tangent as a symbol (above), the values use it.
        for (const auto& e : d.point.entries())
            if (e.name == a.name) out << " (" << a.name << " = " << exact_string(e.value) << " given)";
    }
    if (first && m.angles().empty()) out << "none";
    out << "\n";
    const std::string origin = app::point_origin_note(d.point, app::kCommandLine);
    if (!origin.empty()) out << "           (" << origin << ")\n";
    if (m.velocity()) {
        std::string header = "mean velocity (mean of " + *m.velocity() + "_j";
        for (const auto& [j, name] : names.mean_velocity_names) header += "; j = " + std::to_string(j) + " is " + name;
        s.section(header + "):", d.mean_velocity, "mean(" + *m.velocity() + "_", ")");
    } else {
        s.harmonics();
    }
    for (const auto& c : m.constants())
        s.section("constant   " + c.name + " = sum " + eta + "^j " + c.name + "_j:", d.constants.at(c.name),
                  c.name + "_", "");
    if (m.reversal() && !d.omega_inv.empty()) {
        std::vector<GiNaC::ex> deltas;
        for (const GiNaC::ex& x : d.omega_inv) deltas.push_back(canonical_quotient(x));
        s.section("reversal   " + m.reversal()->parameter + "_inv = sum " + eta + "^p delta_p (with " +
                      m.reversal()->eliminated + " = " + exact_string(m.reversal()->elimination) + "):",
                  deltas, "delta_", "");
    } else if (!d.omega_inv_omitted.empty()) {
        out << "reversal   " << d.omega_inv_omitted << "\n";
    }
    if (m.forcing() && !d.rho.is_zero()) {
        s.section("forcing    first harmonic of " + *m.forcing() + " = " + exact_string(m.forcing_scale()) +
                      " * r0, r0 = sum r_j " + eta + "^j:",
                  d.forcing_amplitude, "r_", "");
        s.row(names.phase, d.phi);
    }
    if (check) {
        out << "self-check " << (check->ok ? "passed" : "FAILED")
            << ": series substituted into the full equations, residual "
            << (check->ok ? "vanishes exactly" : check->failure) << " through order " << d.order << " ("
            << check->checked_orders << " equation-orders)\n";
    }
}

}  // namespace bristlebot::cli
