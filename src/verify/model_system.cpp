#include "verify/model_system.h"

#include "base/errors.h"
#include "model/canonical_print.h"
#include "series/scoped_digits.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <tuple>

namespace bristlebot::verify {

using namespace GiNaC;

namespace {

std::string derivative_name(const std::string& f, int m) { return f + std::string(std::size_t(m), '\''); }

// GiNaC expression -> Bytecode. The program must be the same on every run,
// or the last bits of every integrated value (and every printed digit
// downstream) move between runs. Two things in GiNaC's forms depend on its
// hash order, which follows addresses (ASLR): the order of the operands of
// sums and products, and the sign of a sum inside a product or power
// (mul::eval and power::eval make a sum "unit normal" by the sign of its
// first term in storage order, so one run holds a*(x - y) and the next
// -a*(y - x)). So every subexpression is compiled as a signed value: a
// register that holds its magnitude in an orientation chosen without GiNaC's
// order (the first term of a sum, in sign-free canonical text order, taken
// positive), and a sign. IEEE arithmetic is symmetric under negation, so e
// and -e compile to the same instructions with opposite signs. Terms and
// factors are visited in sign-free canonical text order, and identical
// instructions are emitted once (value numbering), so the program does not
// depend on which subexpressions GiNaC happens to share.
class ExpressionCompiler {
public:
    ExpressionCompiler(Bytecode& code, std::map<ex, std::uint32_t, ex_is_less> inputs, const Model& model)
        : code_(code), model_(model) {
        for (const auto& [e, r] : inputs) memo_.emplace(e, Signed{r, false});
    }

    // A register holding the value of e.
    std::uint32_t compile(const ex& e) { return value(signed_value(e)); }

private:
    struct Signed {
        std::uint32_t reg;
        bool negative;  // the value is -reg
    };

    Signed signed_value(const ex& e) {
        auto it = memo_.find(e);
        if (it != memo_.end()) return it->second;
        const Signed r = build(e);
        memo_.emplace(e, r);
        return r;
    }
    std::uint32_t value(Signed s) { return s.negative ? unary(OpCode::Neg, s.reg) : s.reg; }

    std::uint32_t emit(const Instruction& ins) {
        std::uint64_t bits;
        std::memcpy(&bits, &ins.value, sizeof bits);
        const auto key = std::make_tuple(int(ins.op), ins.a, ins.b, bits);
        auto it = emitted_.find(key);
        if (it != emitted_.end()) return it->second;
        const std::uint32_t r = code_.emit(ins);
        emitted_.emplace(key, r);
        return r;
    }
    std::uint32_t constant(double v) { return emit({OpCode::Constant, 0, 0, v}); }
    std::uint32_t binary(OpCode op, std::uint32_t a, std::uint32_t b) { return emit({op, a, b, 0.0}); }
    std::uint32_t unary(OpCode op, std::uint32_t a, double v = 0.0) { return emit({op, a, 0, v}); }

    double to_double(const ex& e) {
        const ScopedDigits precision(ScopedDigits::for_double);
        const ex v = e.evalf();
        if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
            throw ModelError("model '" + model_.name() + "': the equations contain the non-real constant " +
                             canonical_string(e));
        return ex_to<numeric>(v).to_double();
    }

    // The sign-free text of e (see above): a key that orders terms and
    // factors the same way on every run and is equal for e and -e. It
    // follows the structure the compiler gives e: a sum is written with
    // its first term positive, a product or power of sums from their
    // oriented forms, so nested sums in either of GiNaC's orientations
    // give the same key (canonical_string leaves a lone power of a sum as
    // GiNaC stores it).
    struct Text {
        bool negative;
        std::string text;
        std::string with_sign() const { return negative ? "-" + text : text; }
    };
    const Text& text(const ex& e) {
        auto it = texts_.find(e);
        if (it != texts_.end()) return it->second;
        return texts_.emplace(e, build_text(e)).first->second;
    }
    Text build_text(const ex& e) {
        if (is_a<numeric>(e)) {
            const numeric& n = ex_to<numeric>(e);
            if (n.is_real()) return {n.is_negative(), canonical_string(abs(n))};
            return {false, canonical_string(e)};
        }
        if (is_a<add>(e)) {
            std::vector<Text> terms;
            for (const ex& t : e) terms.push_back(text(t));
            std::sort(terms.begin(), terms.end(), [](const Text& a, const Text& b) {
                return a.text != b.text ? a.text < b.text : a.negative < b.negative;
            });
            std::string s = "(" + terms[0].text;
            for (std::size_t i = 1; i < terms.size(); ++i)
                s += (terms[i].negative == terms[0].negative ? "+" : "-") + terms[i].text;
            return {terms[0].negative, s + ")"};
        }
        if (is_a<mul>(e)) {
            bool negative = false;
            std::string coefficient;
            std::vector<std::string> factors;
            for (const ex& f : e) {
                const Text t = text(f);
                negative = negative != t.negative;
                if (is_a<numeric>(f)) {
                    if (t.text != "1") coefficient = t.text;
                } else
                    factors.push_back(t.text);
            }
            std::sort(factors.begin(), factors.end());
            std::string s = coefficient;
            for (const std::string& f : factors) s += (s.empty() ? "" : "*") + f;
            return {negative, s};
        }
        if (is_a<power>(e)) {
            const ex expo = e.op(1);
            const Text b = text(e.op(0));
            if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer())
                return {b.negative && ex_to<numeric>(expo).is_odd(), b.text + "^" + canonical_string(expo)};
            return {false, "(" + b.with_sign() + ")^(" + text(expo).with_sign() + ")"};
        }
        if (is_a<function>(e)) {
            std::string s = ex_to<function>(e).get_name() + "(";
            for (std::size_t i = 0; i < e.nops(); ++i) s += (i ? "," : "") + text(e.op(i)).with_sign();
            return {false, s + ")"};
        }
        return {false, canonical_string(e)};
    }
    // The operands of a sum or product in the order of their sign-free text.
    exvector sorted_operands(const ex& e) {
        std::vector<std::pair<std::string, ex>> keyed;
        for (const ex& x : e) keyed.push_back({text(x).text, x});
        std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        exvector out;
        for (const auto& [k, x] : keyed) out.push_back(x);
        return out;
    }

    Signed build(const ex& e) {
        if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) {
            const double v = to_double(e);
            return {constant(std::abs(v)), std::signbit(v)};
        }
        if (is_a<symbol>(e))
            throw ModelError("model '" + model_.name() + "': verify cannot give '" + canonical_string(e) +
                             "' a value (not a parameter, unknown, given function or tau)");
        if (is_a<add>(e)) {
            const exvector terms = sorted_operands(e);
            const Signed first = signed_value(terms[0]);
            std::uint32_t r = first.reg;
            for (std::size_t i = 1; i < terms.size(); ++i) {
                const Signed t = signed_value(terms[i]);
                r = binary(t.negative == first.negative ? OpCode::Add : OpCode::Sub, r, t.reg);
            }
            return {r, first.negative};
        }
        if (is_a<mul>(e)) {
            bool negative = false;
            std::vector<std::uint32_t> numerator, denominator;
            for (const ex& f : e) {
                if (!is_a<numeric>(f)) continue;
                const double v = to_double(f);
                negative = negative != std::signbit(v);
                if (std::abs(v) != 1.0) numerator.push_back(constant(std::abs(v)));
            }
            for (const ex& f : sorted_operands(e)) {
                if (is_a<numeric>(f)) continue;
                if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative()) {
                    const Signed d = power_of(f.op(0), -ex_to<numeric>(f.op(1)));
                    negative = negative != d.negative;
                    denominator.push_back(d.reg);
                } else {
                    const Signed n = signed_value(f);
                    negative = negative != n.negative;
                    numerator.push_back(n.reg);
                }
            }
            auto product = [&](const std::vector<std::uint32_t>& v) {
                std::uint32_t r = v[0];
                for (std::size_t i = 1; i < v.size(); ++i) r = binary(OpCode::Mul, r, v[i]);
                return r;
            };
            std::uint32_t r = numerator.empty() ? constant(1.0) : product(numerator);
            if (!denominator.empty()) r = binary(OpCode::Div, r, product(denominator));
            return {r, negative};
        }
        if (is_a<power>(e)) {
            const ex expo = e.op(1);
            if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_real()) {
                const numeric n = ex_to<numeric>(expo);
                if (n.is_negative()) {
                    const Signed d = power_of(e.op(0), -n);
                    return {binary(OpCode::Div, constant(1.0), d.reg), d.negative};
                }
                return power_of(e.op(0), n);
            }
            // a^b = exp(b log a)
            return {unary(OpCode::Exp, binary(OpCode::Mul, compile(expo), unary(OpCode::Log, compile(e.op(0))))),
                    false};
        }
        if (is_a<function>(e)) {
            const std::string name = ex_to<function>(e).get_name();
            if (name == "sin") return {unary(OpCode::Sin, compile(e.op(0))), false};
            if (name == "cos") return {unary(OpCode::Cos, compile(e.op(0))), false};
            if (name == "exp") return {unary(OpCode::Exp, compile(e.op(0))), false};
            if (name == "log") return {unary(OpCode::Log, compile(e.op(0))), false};
            if (name == "atan") return {unary(OpCode::Atan, compile(e.op(0))), false};
            if (name == "sinh") return {unary(OpCode::Sinh, compile(e.op(0))), false};
            if (name == "cosh") return {unary(OpCode::Cosh, compile(e.op(0))), false};
            if (name == "tanh") return {unary(OpCode::Tanh, compile(e.op(0))), false};
            if (name == "tan") {
                const std::uint32_t a = compile(e.op(0));
                return {binary(OpCode::Div, unary(OpCode::Sin, a), unary(OpCode::Cos, a)), false};
            }
            throw ModelError("model '" + model_.name() + "': verify cannot evaluate the function " + name + "()");
        }
        throw ModelError("model '" + model_.name() + "': verify cannot evaluate " + canonical_string(e));
    }

    // base^n for a positive real number n.
    Signed power_of(const ex& base, const numeric& n) {
        if (n.is_equal(1)) return signed_value(base);
        if (n.is_integer()) {
            const Signed b = signed_value(base);
            return {unary(OpCode::PowInt, b.reg, n.to_double()), b.negative && n.is_odd()};
        }
        // A fractional power needs the base's true sign.
        const std::uint32_t b = compile(base);
        if (n.is_equal(numeric(1, 2))) return {unary(OpCode::Sqrt, b), false};
        return {unary(OpCode::Pow, b, to_double(n)), false};
    }

    Bytecode& code_;
    std::map<ex, Signed, ex_is_less> memo_;
    std::map<ex, Text, ex_is_less> texts_;
    std::map<std::tuple<int, std::uint32_t, std::uint32_t, std::uint64_t>, std::uint32_t> emitted_;
    const Model& model_;
};

// Cofactor expansion along the first row: the same expression on every run
// (the matrices are small: one row per unknown).
ex determinant(const std::vector<std::vector<ex>>& M) {
    const std::size_t n = M.size();
    if (n == 1) return M[0][0];
    ex sum = 0;
    for (std::size_t j = 0; j < n; ++j) {
        if (M[0][j].is_zero()) continue;
        std::vector<std::vector<ex>> minor(n - 1);
        for (std::size_t i = 1; i < n; ++i)
            for (std::size_t c = 0; c < n; ++c)
                if (c != j) minor[i - 1].push_back(M[i][c]);
        sum += (j % 2 == 0 ? 1 : -1) * M[0][j] * determinant(minor);
    }
    return sum;
}

}  // namespace

ModelSystem::ModelSystem(std::shared_ptr<const Model> model) : model_(std::move(model)) {
    const Model& m = *model_;
    const std::string where = "model '" + m.name() + "'";
    std::vector<ex> equations;
    for (const ex& e : m.equations()) {
        try {
            equations.push_back(m.angles_to_tangent(e));
        } catch (const std::exception& err) {
            throw ModelError(where + ": " + err.what());
        }
    }

    // The highest derivative of each unknown that occurs in the equations.
    exvector tops;
    for (const FunctionDecl& f : m.functions()) {
        if (!f.unknown) continue;
        int highest = -1;
        for (int k = m.max_derivative(f.name); k >= 0 && highest < 0; --k)
            for (const ex& e : equations)
                if (e.has(m.derivative_symbol(f.name, k))) {
                    highest = k;
                    break;
                }
        if (highest < 0) throw ModelError(where + ": the unknown " + f.name + " appears in no equation");
        unknowns_.push_back(f.name);
        tops_.emplace_back(f.name, highest);
        tops.push_back(m.derivative_symbol(f.name, highest));
        if (highest == 0) algebraic_.push_back(f.name);
        for (int k = 0; k < highest; ++k) state_.push_back({f.name, k});
    }
    const std::string top_list = [&] {
        std::string s;
        for (const auto& [f, k] : tops_) s += (s.empty() ? "" : ", ") + derivative_name(f, k);
        return s;
    }();
    if (equations.size() != tops.size())
        throw ModelError(where + ": verify needs as many equations as unknowns to solve for " + top_list + " (" +
                         std::to_string(equations.size()) + " equations, " + std::to_string(tops.size()) +
                         " unknowns)");
    if (state_.empty()) throw ModelError(where + ": no unknown is differentiated; there is no ODE to integrate");

    // A x = -b with A = d(equations)/d(tops): the tops must enter linearly.
    // normal() only decides (linearity, singularity); the compiled solution
    // is built by Cramer's rule with cofactor determinants, without normal(),
    // whose result can depend on GiNaC's hash order (and so would the last
    // bits of every integrated value).
    const std::size_t n = tops.size();
    std::vector<std::vector<ex>> A(n, std::vector<ex>(n));
    std::vector<ex> b(n);
    exmap zero;
    for (const ex& t : tops) zero[t] = 0;
    for (std::size_t i = 0; i < n; ++i) {
        bool involves = false;
        for (std::size_t j = 0; j < n; ++j) {
            const ex a = equations[i].diff(ex_to<symbol>(tops[j]));
            const ex simplified = normal(a);
            for (const ex& t : tops)
                if (simplified.has(t))
                    throw ModelError(where + ": equation " + std::to_string(i + 1) + " is not linear in " + top_list +
                                     " (verify solves the equations for the highest derivatives)");
            involves = involves || !simplified.is_zero();
            A[i][j] = a;
        }
        if (!involves)
            throw ModelError(where + ": equation " + std::to_string(i + 1) + " involves none of " + top_list +
                             " (an algebraic relation between the unknowns cannot be integrated)");
        b[i] = -equations[i].subs(zero);
    }
    const ex det = determinant(A);
    if (normal(det).is_zero())
        throw ModelError(where + ": the equations cannot be solved for " + top_list +
                         " (their coefficient matrix is singular)");
    // At the zero-order state the matrix must be regular, or the solved
    // right-hand side is singular exactly where the orbit lives.
    {
        exmap rest;
        for (const FunctionDecl& f : m.functions()) {
            // (A resonant unknown's zero-order value depends on tau: x_0 = 2 cos tau.)
            const ex value = f.unknown ? f.zero_order : f.fixed_part.subs(m.small() == 0);
            for (int k = 0; k <= m.max_derivative(f.name); ++k)
                rest[m.derivative_symbol(f.name, k)] = k == 0 ? value : value.diff(m.tau(), k);
        }
        for (const ConstantDecl& c : m.constants()) rest[c.symbol] = c.zero_order;
        rest[m.small()] = 0;
        if (normal(det.subs(rest, subs_options::no_pattern)).is_zero())
            throw ModelError(where + ": the equations cannot be solved for " + top_list +
                             " at the zero-order state (their coefficient matrix is singular there)");
    }
    std::vector<ex> solution(n);
    for (std::size_t j = 0; j < n; ++j) {
        std::vector<std::vector<ex>> Aj = A;
        for (std::size_t i = 0; i < n; ++i) Aj[i][j] = b[i];
        solution[j] = determinant(Aj) / det;
    }

    // A linear eigenproblem: every rate linear and homogeneous in the state
    // (decided on the rational functions by normal(), which is exact there).
    {
        exmap zero_state;
        for (const StateEntry& s : state_) zero_state[m.derivative_symbol(s.function, s.derivative)] = 0;
        linear_ = !m.constants().empty() && algebraic_.empty();
        for (std::size_t u = 0; u < n && linear_; ++u) {
            linear_ = normal(solution[u].subs(zero_state, subs_options::no_pattern)).is_zero();
            for (const StateEntry& s : state_) {
                const ex slope = normal(solution[u].diff(ex_to<symbol>(m.derivative_symbol(s.function, s.derivative))));
                for (const StateEntry& r : state_) linear_ = linear_ && !slope.has(m.derivative_symbol(r.function, r.derivative));
            }
        }
    }

    // Program inputs: state, constants, tau, small, parameters, given functions.
    std::map<ex, std::uint32_t, ex_is_less> inputs;
    std::uint32_t next = 0;
    for (const StateEntry& s : state_) inputs[m.derivative_symbol(s.function, s.derivative)] = next++;
    for (const ConstantDecl& c : m.constants()) {
        constants_.push_back(c.name);
        inputs[c.symbol] = next++;
    }
    inputs[m.tau()] = next++;
    inputs[m.small()] = next++;
    for (const Parameter& p : m.parameters()) parameter_symbols_.push_back(p.symbol);
    for (const AngleParameter& a : m.angles()) parameter_symbols_.push_back(a.tan_symbol);
    for (const ex& p : parameter_symbols_) inputs[p] = next++;
    for (const FunctionDecl& f : m.functions()) {
        if (f.unknown) continue;
        for (int k = 0; k <= m.max_derivative(f.name); ++k) {
            const ex s = m.derivative_symbol(f.name, k);
            bool used = false;
            for (const ex& x : solution) used = used || x.has(s);
            if (!used) continue;
            given_.emplace_back(f.name, k);
            inputs[s] = next++;
        }
    }
    program_ = Bytecode(next);
    ExpressionCompiler compiler(program_, inputs, m);
    std::vector<std::uint32_t> results;
    // dx/dtau: the next derivative of the same unknown, or its solved top.
    for (const StateEntry& s : state_) {
        std::size_t u = 0;
        while (tops_[u].first != s.function) ++u;
        const ex rhs =
            s.derivative + 1 < tops_[u].second ? ex(m.derivative_symbol(s.function, s.derivative + 1)) : solution[u];
        results.push_back(compiler.compile(rhs));
    }
    // The constants' rates: c' = 0.
    for (std::size_t c = 0; c < constants_.size(); ++c) results.push_back(compiler.compile(ex(0)));
    for (const std::string& a : algebraic_) {
        std::size_t u = 0;
        while (tops_[u].first != a) ++u;
        results.push_back(compiler.compile(solution[u]));
    }
    for (std::uint32_t r : results) program_.add_result(r);
}

std::vector<std::string> ModelSystem::solved_for() const {
    std::vector<std::string> out;
    for (const auto& [f, k] : tops_) out.push_back(derivative_name(f, k));
    return out;
}

std::size_t ModelSystem::locate(const std::string& name) const {
    for (std::size_t i = 0; i < state_.size(); ++i)
        if (state_[i].function == name && state_[i].derivative == 0) return i;
    for (std::size_t i = 0; i < algebraic_.size(); ++i)
        if (algebraic_[i] == name) return dimension() + i;
    throw InternalError("verify: " + name + " is not an unknown of the model");
}

TrigSeries ModelSystem::truncated(const Derivation& d, const std::string& name, double eta, int order) {
    TrigSeries s;
    const auto it = d.series.find(name);
    if (it == d.series.end()) throw InternalError("verify: the derivation has no series " + name);
    double power = 1.0;
    for (int j = 0; j <= order && j < int(it->second.size()); ++j, power *= eta) {
        for (const Harmonic& h : it->second[std::size_t(j)]) {
            if (std::size_t(h.k) >= s.a.size()) {
                s.a.resize(std::size_t(h.k) + 1, 0.0);
                s.b.resize(std::size_t(h.k) + 1, 0.0);
            }
            s.a[std::size_t(h.k)] += power * d.value(h.cos);
            s.b[std::size_t(h.k)] += power * d.value(h.sin);
        }
    }
    if (s.a.empty()) s.a = s.b = {0.0};
    return s;
}

CompiledRhs ModelSystem::instantiate(const Derivation& d, double eta, int order) const {
    CompiledRhs rhs;
    rhs.program = program_;
    rhs.state_dim = dimension();
    rhs.small = eta;
    for (const ex& p : parameter_symbols_) rhs.parameters.push_back(d.value(p));
    std::size_t input = dimension() + 2 + parameter_symbols_.size();
    for (const auto& [f, k] : given_) {
        GivenInput g;
        g.input = input++;
        g.derivative = k;
        g.series = truncated(d, f, eta, order);
        rhs.given.push_back(std::move(g));
    }
    std::ostringstream os;
    os.precision(10);
    os << "equations of model '" << model_->name() << "' at " << model_->small().get_name() << "=" << eta;
    rhs.description = os.str();
    return rhs;
}

}  // namespace bristlebot::verify
