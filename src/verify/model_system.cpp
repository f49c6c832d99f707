#include "verify/model_system.h"

#include "base/errors.h"
#include "model/canonical_print.h"
#include "series/scoped_digits.h"

#include <map>
#include <sstream>

namespace bristlebot::verify {

using namespace GiNaC;

namespace {

std::string derivative_name(const std::string& f, int m) { return f + std::string(std::size_t(m), '\''); }

// GiNaC expression -> Bytecode, one register per distinct subexpression.
// Sums and products are compiled in canonical operand order, so the
// rounding (and every printed digit downstream) is the same on every run.
class ExpressionCompiler {
public:
    ExpressionCompiler(Bytecode& code, std::map<ex, std::uint32_t, ex_is_less> inputs, const Model& model)
        : code_(code), memo_(std::move(inputs)), model_(model) {}

    std::uint32_t compile(const ex& e) {
        auto it = memo_.find(e);
        if (it != memo_.end()) return it->second;
        const std::uint32_t r = build(e);
        memo_.emplace(e, r);
        return r;
    }

private:
    std::uint32_t constant(double v) { return code_.emit({OpCode::Constant, 0, 0, v}); }
    std::uint32_t binary(OpCode op, std::uint32_t a, std::uint32_t b) { return code_.emit({op, a, b, 0.0}); }
    std::uint32_t unary(OpCode op, std::uint32_t a, double v = 0.0) { return code_.emit({op, a, 0, v}); }

    std::uint32_t build(const ex& e) {
        if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) {
            const ScopedDigits precision(ScopedDigits::for_double);
            const ex v = e.evalf();
            if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
                throw ModelError("model '" + model_.name() + "': the equations contain the non-real constant " + canonical_string(e));
            return constant(ex_to<numeric>(v).to_double());
        }
        if (is_a<symbol>(e))
            throw ModelError("model '" + model_.name() + "': verify cannot give '" + canonical_string(e) +
                             "' a value (not a parameter, unknown, given function or tau)");
        if (is_a<add>(e)) {
            const exvector ops = canonical_operands(e);
            std::uint32_t r = compile(ops[0]);
            for (std::size_t i = 1; i < ops.size(); ++i) r = binary(OpCode::Add, r, compile(ops[i]));
            return r;
        }
        if (is_a<mul>(e)) {
            exvector numerator, denominator;
            for (const ex& f : canonical_operands(e)) {
                if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative())
                    denominator.push_back(power(f.op(0), -f.op(1)));
                else
                    numerator.push_back(f);
            }
            bool negate = false;
            if (!numerator.empty() && numerator.front().is_equal(-1)) {
                negate = true;
                numerator.erase(numerator.begin());
            }
            auto product = [&](const exvector& v) {
                std::uint32_t r = compile(v[0]);
                for (std::size_t i = 1; i < v.size(); ++i) r = binary(OpCode::Mul, r, compile(v[i]));
                return r;
            };
            std::uint32_t r = numerator.empty() ? constant(1.0) : product(numerator);
            if (!denominator.empty()) r = binary(OpCode::Div, r, product(denominator));
            return negate ? unary(OpCode::Neg, r) : r;
        }
        if (is_a<power>(e)) {
            const ex base = e.op(0), expo = e.op(1);
            if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_real()) {
                const numeric n = ex_to<numeric>(expo);
                if (n.is_integer()) {
                    if (n.is_equal(-1)) return binary(OpCode::Div, constant(1.0), compile(base));
                    return unary(OpCode::PowInt, compile(base), n.to_double());
                }
                if (n.is_equal(numeric(1, 2))) return unary(OpCode::Sqrt, compile(base));
                if (n.is_equal(numeric(-1, 2))) return binary(OpCode::Div, constant(1.0), unary(OpCode::Sqrt, compile(base)));
                const ScopedDigits precision(ScopedDigits::for_double);
                return unary(OpCode::Pow, compile(base), ex_to<numeric>(expo.evalf()).to_double());
            }
            // a^b = exp(b log a)
            return unary(OpCode::Exp, binary(OpCode::Mul, compile(expo), unary(OpCode::Log, compile(base))));
        }
        if (is_a<function>(e)) {
            const std::string name = ex_to<function>(e).get_name();
            if (name == "sin") return unary(OpCode::Sin, compile(e.op(0)));
            if (name == "cos") return unary(OpCode::Cos, compile(e.op(0)));
            if (name == "exp") return unary(OpCode::Exp, compile(e.op(0)));
            if (name == "log") return unary(OpCode::Log, compile(e.op(0)));
            if (name == "tan") {
                const std::uint32_t a = compile(e.op(0));
                return binary(OpCode::Div, unary(OpCode::Sin, a), unary(OpCode::Cos, a));
            }
            throw ModelError("model '" + model_.name() + "': verify cannot evaluate the function " + name + "()");
        }
        throw ModelError("model '" + model_.name() + "': verify cannot evaluate " + canonical_string(e));
    }

    Bytecode& code_;
    std::map<ex, std::uint32_t, ex_is_less> memo_;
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
                         std::to_string(equations.size()) + " equations, " + std::to_string(tops.size()) + " unknowns)");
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
            const ex value = f.unknown ? f.zero_order : f.fixed_part.subs(m.small() == 0);
            for (int k = 0; k <= m.max_derivative(f.name); ++k)
                rest[m.derivative_symbol(f.name, k)] = k == 0 ? value : (f.unknown ? ex(0) : value.diff(m.tau(), k));
        }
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

    // Program inputs: state, tau, small, parameters, given functions.
    std::map<ex, std::uint32_t, ex_is_less> inputs;
    std::uint32_t next = 0;
    for (const StateEntry& s : state_) inputs[m.derivative_symbol(s.function, s.derivative)] = next++;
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
        const ex rhs = s.derivative + 1 < tops_[u].second ? ex(m.derivative_symbol(s.function, s.derivative + 1))
                                                          : solution[u];
        results.push_back(compiler.compile(rhs));
    }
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
        if (algebraic_[i] == name) return state_.size() + i;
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
    rhs.state_dim = state_.size();
    rhs.small = eta;
    for (const ex& p : parameter_symbols_) rhs.parameters.push_back(d.value(p));
    std::size_t input = state_.size() + 2 + parameter_symbols_.size();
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
