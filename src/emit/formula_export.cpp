#include "emit/formula_export.h"

#include "base/errors.h"
#include "model/canonical_print.h"
#include "model/model_library.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace bristlebot {

using namespace GiNaC;
namespace fs = std::filesystem;

std::vector<CoefficientEntry> coefficient_entries(const Derivation& d) {
    using Kind = CoefficientEntry::Kind;
    std::vector<CoefficientEntry> out;
    for (const auto& name : d.series_names) {
        const auto& orders = d.series.at(name);
        for (std::size_t j = 0; j < orders.size(); ++j)
            for (const Harmonic& h : orders[j]) {
                const std::string stem = name + "_" + std::to_string(j) + "_";
                out.push_back({Kind::Series, name, int(j), h.k, true, stem + "cos_" + std::to_string(h.k), h.cos});
                if (h.k > 0)
                    out.push_back({Kind::Series, name, int(j), h.k, false, stem + "sin_" + std::to_string(h.k), h.sin});
            }
    }
    auto list = [&](Kind kind, const std::string& stem, const std::vector<ex>& values) {
        for (std::size_t j = 0; j < values.size(); ++j)
            out.push_back({kind, "", int(j), 0, true, stem + std::to_string(j), values[j]});
    };
    list(Kind::MeanVelocity, "mean_velocity_", d.mean_velocity);
    list(Kind::ForcingAmplitude, "forcing_amplitude_", d.forcing_amplitude);
    list(Kind::EtaOfR0, "eta_of_r0_", d.eta_of_r0);
    list(Kind::OmegaInv, "omega_inv_", d.omega_inv);
    out.push_back({Kind::Rho, "", 0, 0, true, "rho", d.rho});
    out.push_back({Kind::Phi, "", 0, 0, true, "phi", d.phi});
    for (const auto& c : d.model->constants()) {
        const auto& values = d.constants.at(c.name);
        for (std::size_t j = 0; j < values.size(); ++j)
            out.push_back({Kind::Constant, c.name, int(j), 0, true, "constant_" + c.name + "_" + std::to_string(j),
                           values[j]});
    }
    return out;
}

std::vector<FreeParameter> free_parameters(const Derivation& d) {
    std::vector<FreeParameter> out;
    const Model& m = *d.model;
    for (const auto& p : m.parameters())
        if (ex(p.symbol).subs(d.point.substitutions()).is_equal(p.symbol))
            out.push_back({p.name, p.symbol, p.positive});
    for (const auto& a : m.angles())
        if (ex(a.tan_symbol).subs(d.point.substitutions()).is_equal(a.tan_symbol))
            out.push_back({a.tan_symbol.get_name(), a.tan_symbol, true});  // angle in (0, pi/2)
    return out;
}

// A word for a POSIX shell: as it is when it holds only characters no shell
// treats specially, else in single quotes (a ' inside as '\''). A control
// character (a newline in a file name) has no place in a one-line comment: it
// is written as '?' (such a path has to be typed by hand).
static std::string shell_word(const std::string& w) {
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](unsigned char c) {
        return std::isalnum(c) || (c != 0 && std::strchr("_./+-=,:@%", c) != nullptr);
    });
    if (plain) return w;
    std::string out = "'";
    for (unsigned char c : w) {
        if (c == '\'') out += "'\\''";
        else out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
    }
    return out + "'";
}

// What --model must say to load this model again: the name it was looked up by
// (load_model reads a bare name NAME as DIR/NAME.model of the model library), or
// else the path as the user gave it, relative to where they ran the export. The
// model's declared name would not find a model read from a file of their own.
static std::string model_argument(const Model& m) {
    const fs::path source(m.source());
    const std::string stem = source.stem().string();
    if (source.extension() == ".model")
        for (const auto& dir : derivations_dirs())
            if (dir / (stem + ".model") == source) return stem;
    return m.source();
}

std::string regenerate_command(const Derivation& d, const std::string& output) {
    std::string at;
    for (const auto& e : d.point.entries())
        if (!e.derived()) at += (at.empty() ? "" : ",") + e.name + "=" + canonical_string(e.value);
    std::string cmd = "bristlebot export --model " + shell_word(model_argument(*d.model)) + " --order " +
                      std::to_string(d.order);
    // All symbolic for a model with an example point: without --symbolic the
    // command would use the example point.
    if (at.empty() && !d.model->example_point().empty()) cmd += " --symbolic";
    if (!at.empty()) cmd += " --at " + at;
    return cmd + " " + output;
}

std::string example_coefficient_name(const Derivation& d) {
    if (d.mean_velocity.size() > 2) return "mean_velocity_2";
    const auto entries = coefficient_entries(d);
    return entries.empty() ? "mean_velocity_2" : entries.front().name;
}

std::string provenance_comment(const Derivation& d, const std::string& open, const std::string& close,
                               const std::string& order_break,
                               const std::function<std::string(const std::string&)>& text) {
    const Model& m = *d.model;
    std::ostringstream out;
    out << open << "Generated by bristlebot export: model " << text(m.name());
    if (!m.title().empty()) out << " (" << text(m.title()) << ")";
    out << order_break << "order " << d.order << " in " << text(m.small().get_name()) << ", coefficient ring "
        << d.ring << "." << close << "\n";
    if (!d.point.empty()) {
        out << open << "Parameter point:";
        for (const auto& e : d.point.entries()) out << " " << text(e.name + "=" + canonical_string(e.value));
        out << "." << close << "\n";
    }
    return out.str();
}

std::string parenthesized_fraction(const numeric& n) {
    std::ostringstream o;
    o << "(" << n.numer() << "/" << n.denom() << ")";
    return o.str();
}

namespace {

// Binding strength of what an expression prints as: an operand binding
// less tightly than its context is parenthesized.
enum Precedence { kSum = 1, kProduct = 2, kPower = 3, kAtom = 4 };

class FormulaPrinter {
public:
    explicit FormulaPrinter(const FormulaSyntax& s) : s_(s) {}

    std::string print(const ex& e, int context) const {
        int prec = kAtom;
        const std::string text = bare(e, prec);
        return prec < context ? "(" + text + ")" : text;
    }

private:
    const FormulaSyntax& s_;

    std::string number(const numeric& n, int& prec) const {
        if (!n.is_rational())
            throw InternalError("formula export: a floating-point or complex number (" + canonical_string(n) + ")");
        std::string t;
        if (n.is_integer()) {
            std::ostringstream o;
            o << n;
            t = o.str();
        } else {
            t = (n.is_negative() ? "-" : "") + s_.fraction(abs(n));
        }
        prec = n.is_negative() ? kSum : kAtom;
        return t;
    }

    std::string bare(const ex& e, int& prec) const {
        prec = kAtom;
        if (is_a<numeric>(e)) return number(ex_to<numeric>(e), prec);
        if (is_a<symbol>(e)) return s_.symbol(ex_to<symbol>(e).get_name());
        if (is_a<constant>(e)) {
            if (e.is_equal(Pi)) return s_.pi;
            throw InternalError("formula export: constant " + canonical_string(e));
        }
        if (is_a<add>(e) && !s_.sum_call.empty() && e.nops() > 8) {
            std::string out = s_.sum_call + "(";
            for (const ex& t : canonical_operands(e)) out += (out.back() == '(' ? "" : ", ") + print(t, kSum);
            return out + ")";
        }
        if (is_a<add>(e)) {
            prec = kSum;
            std::string out;
            for (const ex& t : canonical_operands(e)) {
                const std::string term = print(t, kSum);
                if (out.empty())
                    out = term;
                else if (term[0] == '-')
                    out += " - " + term.substr(1);
                else
                    out += " + " + term;
            }
            return out;
        }
        if (is_a<mul>(e)) return product(e, prec);
        if (is_a<power>(e)) {
            const ex expo = e.op(1);
            const bool integer = is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer();
            if ((integer && is_a<add>(e.op(0))) || (is_a<numeric>(expo) && ex_to<numeric>(expo).is_negative()))
                return product(e, prec);  // sign convention of sums, denominators
            return power_text(e.op(0), expo, prec);
        }
        if (is_a<function>(e)) return call(e);
        throw InternalError("formula export: unsupported expression " + canonical_string(e));
    }

    std::string power_text(const ex& base, const ex& expo, int& prec) const {
        if (expo.is_equal(numeric(1, 2))) return s_.sqrt + s_.open_call + print(base, kSum) + s_.close_call;
        prec = kPower;
        int p = kAtom;
        std::string x = bare(expo, p);
        if (p < kAtom || !(is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer())) x = "(" + x + ")";
        return print(base, kAtom) + s_.power + x;
    }

    // c * a * b / (d * e): a numeric coefficient, factors with positive
    // exponents over factors with negative ones.
    std::string product(const ex& e, int& prec) const {
        numeric c = 1;
        // (base, exponent) pairs, never rebuilt as GiNaC powers: GiNaC would
        // pull a normalized sum's sign out again.
        std::vector<std::pair<ex, ex>> up, down;
        const exvector factors = is_a<mul>(e) ? canonical_operands(e) : exvector{e};
        for (const ex& f : factors) {
            if (is_a<numeric>(f)) {
                c *= ex_to<numeric>(f);
                continue;
            }
            ex base = f, expo = 1;
            if (is_a<power>(f)) base = f.op(0), expo = f.op(1);
            const bool integer = is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer();
            // A sum of negative sign is negated (the same convention as the JSON's
            // canonical_string), so that a and -(-a) print the same bytes.
            if (is_a<add>(base) && integer && canonical_sum_sign(base) < 0) {
                base = expand(-base);
                if (ex_to<numeric>(expo).is_odd()) c = -c;
            }
            if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_negative())
                down.push_back({base, -expo});
            else
                up.push_back({base, expo});
        }
        prec = kProduct;
        const bool negative = c.is_negative();
        c = abs(c);
        std::vector<std::string> num, den;
        // The coefficient stays one exact number (p/q), never p divided later.
        if (!c.is_equal(1) || up.empty()) {
            int p = kAtom;
            num.push_back(number(c, p));
        }
        // Sorted by their text after the sign convention (GiNaC's operand
        // order follows the stored, unnormalized sums).
        std::vector<std::string> up_text, down_text;
        for (const auto& [b, x] : up) up_text.push_back(factor(b, x));
        for (const auto& [b, x] : down) down_text.push_back(factor(b, x));
        std::sort(up_text.begin(), up_text.end());
        std::sort(down_text.begin(), down_text.end());
        num.insert(num.end(), up_text.begin(), up_text.end());
        den = down_text;
        std::string out;
        for (const auto& t : num) out += (out.empty() ? "" : s_.times) + t;
        if (den.size() == 1)
            out += s_.divide + den[0];
        else if (den.size() > 1) {
            std::string d;
            for (const auto& t : den) d += (d.empty() ? "" : s_.times) + t;
            out += s_.divide + "(" + d + ")";
        }
        if (negative) {
            prec = kSum;
            return "-" + out;
        }
        return out;
    }

    // base^expo as a factor of a product (parenthesized below a power).
    std::string factor(const ex& base, const ex& expo) const {
        if (expo.is_equal(1)) return print(base, kPower);
        int p = kAtom;
        const std::string t = power_text(base, expo, p);
        return p < kPower ? "(" + t + ")" : t;
    }

    std::string call(const ex& e) const {
        const std::string name = ex_to<function>(e).get_name();
        auto it = s_.functions.find(name);
        if (it == s_.functions.end())
            throw InternalError("formula export: function " + name + " has no name in the target");
        exvector args(e.begin(), e.end());
        if (name == "atan2" && s_.atan2_x_first) std::swap(args[0], args[1]);
        std::string out = it->second + s_.open_call;
        for (std::size_t i = 0; i < args.size(); ++i) out += (i ? ", " : "") + print(args[i], kSum);
        return out + s_.close_call;
    }
};

}  // namespace

std::string formula(const ex& e, const FormulaSyntax& syntax) { return FormulaPrinter(syntax).print(e, kSum); }

}  // namespace bristlebot
