#include "engine/expression_graph.h"

#include "base/errors.h"
#include "model/canonical_print.h"

#include <sstream>

namespace bristlebot {

using namespace GiNaC;

ExpressionGraph::ExpressionGraph(const Model& model) : model_(model) {
    for (const auto& fn : model.functions()) {
        for (int m = 0; m <= model.max_derivative(fn.name); ++m) {
            const ex sym = model.derivative_symbol(fn.name, m);
            function_symbols_.append(sym);
            ex value = 0;
            if (m == 0) value = fn.unknown ? fn.zero_order : fn.fixed_part.subs(model.small() == 0);
            zero_order_[sym] = value;
        }
    }
    // The unknown constants are series too: Function nodes numbered after
    // the model's functions, constant in tau (derivative 0 only).
    for (const auto& c : model.constants()) {
        function_symbols_.append(c.symbol);
        zero_order_[c.symbol] = c.zero_order;
    }
    for (std::size_t i = 0; i < model.equations().size(); ++i) {
        const ex rewritten = model.angles_to_tangent(model.equations()[i]);
        equation_ex_.push_back(rewritten);
        context_ = model.source() + ":" + std::to_string(model.equation_line(i)) + ": ";
        equations_.push_back(compile(rewritten));
    }
    for (const auto& o : model.outputs()) {
        const ex rewritten = model.angles_to_tangent(o.expression);
        output_ex_[o.name] = rewritten;
        context_ = model.source() + ": output " + o.name + ": ";
        outputs_[o.name] = compile(rewritten);
    }
    for (std::size_t f = 0; f < model.functions().size(); ++f)
        if (!model.functions()[f].unknown) {
            context_ = model.source() + ": ansatz " + model.functions()[f].name + ": ";
            ansatz_[static_cast<int>(f)] = compile(model.functions()[f].fixed_part);
        }
}

void ExpressionGraph::fail(const std::string& what) const { throw ModelError(context_ + what); }

int ExpressionGraph::output(const std::string& name) const {
    auto it = outputs_.find(name);
    if (it == outputs_.end()) throw InternalError("no output named " + name);
    return it->second;
}

const ex& ExpressionGraph::output_expression(const std::string& name) const {
    auto it = output_ex_.find(name);
    if (it == output_ex_.end()) throw InternalError("no output named " + name);
    return it->second;
}

int ExpressionGraph::ansatz(int function) const {
    auto it = ansatz_.find(function);
    return it == ansatz_.end() ? -1 : it->second;
}

bool ExpressionGraph::is_constant(const ex& e) const {
    if (e.has(model_.small()) || e.has(model_.tau())) return false;
    for (const ex& s : function_symbols_)
        if (e.has(s)) return false;
    return true;
}

ex ExpressionGraph::zero_order_value(const ex& e) const {
    try {
        return normal(e.subs(model_.small() == 0).subs(zero_order_));
    } catch (const std::overflow_error&) {
    } catch (const pole_error&) {
    }
    fail("division by zero at order 0 in " + model_.user_string(e));
}

int ExpressionGraph::add_node(GraphNode n, const ex& key) {
    nodes_.push_back(std::move(n));
    const int id = static_cast<int>(nodes_.size()) - 1;
    memo_[key] = id;
    return id;
}

int ExpressionGraph::product(int a, int b) {
    if (a > b) std::swap(a, b);
    auto it = products_.find({a, b});
    if (it != products_.end()) return it->second;
    nodes_.push_back(GraphNode{NodeOp::Mul, {a, b}});
    const int id = static_cast<int>(nodes_.size()) - 1;
    products_[{a, b}] = id;
    return id;
}

int ExpressionGraph::unary(NodeOp op, int arg, const ex& value) {
    const auto key = std::make_tuple(static_cast<int>(op), arg, canonical_string(value));
    auto it = unary_.find(key);
    if (it != unary_.end()) return it->second;
    GraphNode n{op, {arg}};
    n.value = value;
    nodes_.push_back(std::move(n));
    const int id = static_cast<int>(nodes_.size()) - 1;
    unary_[key] = id;
    return id;
}

int ExpressionGraph::constant_node(const ex& value) {
    auto it = memo_.find(value);
    if (it != memo_.end()) return it->second;
    return add_node(GraphNode{NodeOp::Constant, {}, value}, value);
}

int ExpressionGraph::scale_node(const ex& factor, int arg) {
    if (factor.is_equal(1)) return arg;
    return unary(NodeOp::Scale, arg, factor);
}

int ExpressionGraph::compile(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    if (is_constant(e)) return add_node(GraphNode{NodeOp::Constant, {}, e}, e);
    if (e.is_equal(model_.small())) return add_node(GraphNode{NodeOp::Small}, e);
    if (is_a<symbol>(e)) {
        for (std::size_t f = 0; f < model_.functions().size(); ++f)
            for (int m = 0; m <= model_.max_derivative(model_.functions()[f].name); ++m)
                if (e.is_equal(model_.derivative_symbol(model_.functions()[f].name, m))) {
                    GraphNode n{NodeOp::Function};
                    n.function = static_cast<int>(f);
                    n.derivative = m;
                    return add_node(n, e);
                }
        const int c = model_.constant_index(ex_to<symbol>(e).get_name());
        if (c >= 0 && e.is_equal(model_.constants()[static_cast<std::size_t>(c)].symbol)) {
            GraphNode n{NodeOp::Function};
            n.function = constant_function(c);
            return add_node(n, e);
        }
        throw InternalError("unexpected symbol " + model_.user_string(e));
    }
    if (is_a<add>(e)) {
        GraphNode n{NodeOp::Add};
        ex constant = 0;
        // Operands in canonical order, not GiNaC's hash order: floating rings
        // then group sums and products the same way on every run.
        for (const ex& term : canonical_operands(e)) {
            if (is_constant(term))
                constant += term;
            else
                n.args.push_back(compile(term));
        }
        if (!constant.is_zero()) n.args.push_back(compile(constant));
        return add_node(n, e);
    }
    if (is_a<mul>(e)) {
        ex constant = 1;
        int acc = -1;
        for (const ex& factor : canonical_operands(e)) {
            if (is_constant(factor)) {
                constant *= factor;
                continue;
            }
            const int f = compile(factor);
            acc = acc < 0 ? f : product(acc, f);
        }
        if (constant.is_equal(1)) return acc;
        return add_node(GraphNode{NodeOp::Scale, {acc}, constant}, e);
    }
    if (is_a<power>(e)) {
        const int id = compile_power(e);
        memo_[e] = id;
        return id;
    }
    if (is_ex_the_function(e, sin)) return compile_trig(e, true);
    if (is_ex_the_function(e, cos)) return compile_trig(e, false);
    if (is_ex_the_function(e, tanh) || is_ex_the_function(e, tan) || is_ex_the_function(e, atan) ||
        is_ex_the_function(e, sinh) || is_ex_the_function(e, cosh)) {
        const int id = compile_integral_function(e);
        memo_[e] = id;
        return id;
    }
    if (is_ex_the_function(e, exp) || is_ex_the_function(e, log)) {
        const int id = compile_exp_log(e, is_ex_the_function(e, log));
        memo_[e] = id;
        return id;
    }
    fail("unsupported term " + model_.user_string(e));
}

ex ExpressionGraph::split(const ex& x, const char* what, const ex& whole, int& small_node) {
    const int node = compile(x);
    const ex x0 = zero_order_value(x);
    if (x0.has(model_.tau()))
        fail(std::string("the argument of ") + what + " in " + model_.user_string(whole) +
             " must have a constant zero-order value (it is " + model_.user_string(x0) + ")");
    small_node = unary(NodeOp::SmallPart, node);
    return x0;
}

int ExpressionGraph::compile_power(const ex& e) {
    const ex expo = e.op(1);
    if (!is_a<numeric>(expo) || !ex_to<numeric>(expo).is_rational())
        fail("the exponent must be a rational number in " + model_.user_string(e));
    const numeric a = ex_to<numeric>(expo);
    if (a.is_pos_integer()) {
        long p = a.to_long();
        const int base = compile(e.op(0));
        int result = -1, square = base;
        while (p > 0) {  // binary powering
            if (p & 1) result = result < 0 ? square : product(result, square);
            p >>= 1;
            if (p > 0) square = product(square, square);
        }
        return result;
    }
    int s = -1;
    const ex x0 = split(e.op(0), "a negative or fractional power", e, s);
    if (x0.is_zero())
        fail(model_.user_string(e) + " needs a nonzero constant part: its base " + model_.user_string(e.op(0)) +
             " vanishes at order 0 (a negative or fractional power has no Taylor series there)");
    if (!a.is_integer() && is_a<numeric>(x0) && !(ex_to<numeric>(x0).is_real() && ex_to<numeric>(x0).is_positive()))
        fail(model_.user_string(e) + " needs a positive constant part: its base is " + model_.user_string(x0) +
             " at order 0");
    // (x0 + s)^a = x0^a (1 + s/x0)^a
    const int u = scale_node(normal(1 / x0), s);
    return scale_node(pow(x0, a), unary(NodeOp::Pow1p, u, a));
}

int ExpressionGraph::compile_exp_log(const ex& e, bool is_log) {
    int s = -1;
    const ex x0 = split(e.op(0), is_log ? "log" : "exp", e, s);
    if (!is_log) return scale_node(exp(x0), unary(NodeOp::Exp, s));
    if (x0.is_zero())
        fail(model_.user_string(e) + " needs a nonzero constant part: its argument " + model_.user_string(e.op(0)) +
             " vanishes at order 0 (log has no Taylor series there)");
    if (is_a<numeric>(x0) && !(ex_to<numeric>(x0).is_real() && ex_to<numeric>(x0).is_positive()))
        fail(model_.user_string(e) + " needs a positive constant part: its argument is " + model_.user_string(x0) +
             " at order 0");
    // log(x0 + s) = log x0 + log(1 + s/x0)
    const int l = unary(NodeOp::Log1p, scale_node(normal(1 / x0), s));
    const ex c = log(x0);
    if (c.is_zero()) return l;
    GraphNode sum{NodeOp::Add, {l, constant_node(c)}};
    nodes_.push_back(std::move(sum));
    return static_cast<int>(nodes_.size()) - 1;
}

int ExpressionGraph::add2(int a, int b) {
    nodes_.push_back(GraphNode{NodeOp::Add, {a, b}});
    return static_cast<int>(nodes_.size()) - 1;
}

int ExpressionGraph::integral(int small_part, const ex& start) {
    GraphNode n{NodeOp::Integral, {small_part}, start};
    nodes_.push_back(std::move(n));
    return static_cast<int>(nodes_.size()) - 1;
}

int ExpressionGraph::compile_integral_function(const ex& e) {
    const std::string name = ex_to<function>(e).get_name();
    int s = -1;
    const ex x0 = split(e.op(0), name.c_str(), e, s);
    if (name == "sinh" || name == "cosh") {
        auto it = hyperbolic_.find(s);
        if (it == hyperbolic_.end()) {
            const int S = integral(s, 0), C = integral(s, 1);
            nodes_[static_cast<std::size_t>(S)].partner = C;
            nodes_[static_cast<std::size_t>(C)].partner = S;
            it = hyperbolic_.emplace(s, std::make_pair(S, C)).first;
        }
        const auto [S, C] = it->second;
        // sinh(x0 + s) = sinh x0 C + cosh x0 S,  cosh(x0 + s) = cosh x0 C + sinh x0 S.
        const ex sh = sinh(x0), ch = cosh(x0);
        const ex with_c = name == "sinh" ? sh : ch, with_s = name == "sinh" ? ch : sh;
        if (with_c.is_zero()) return scale_node(with_s, S);
        return add2(scale_node(with_c, C), scale_node(with_s, S));
    }
    if (name == "atan") {
        // atan' x = 1 / (1 + x^2): x real, so 1 + x_0^2 > 0.
        const int factor = compile(pow(1 + pow(e.op(0), 2), -1));
        const int A = integral(s, atan(x0));
        nodes_[static_cast<std::size_t>(A)].partner = factor;
        return A;
    }
    // tanh' = 1 - tanh^2, tan' = 1 + tan^2: the factor 1 -+ F^2 is built after F.
    const bool hyperbolic = name == "tanh";
    const int F = integral(s, hyperbolic ? tanh(x0) : tan(x0));
    const int square = scale_node(hyperbolic ? -1 : 1, product(F, F));
    nodes_[static_cast<std::size_t>(F)].partner = add2(constant_node(1), square);
    return F;
}

int ExpressionGraph::compile_trig(const ex& e, bool sine) {
    const ex arg = expand(e.op(0));
    // cos(k tau), sin(k tau): the forcing harmonics (the model checked k).
    const ex k = arg.coeff(model_.tau(), 1);
    if (is_a<numeric>(k) && ex_to<numeric>(k).is_pos_integer() && arg.is_equal(expand(k * model_.tau()))) {
        GraphNode n{NodeOp::Harmonic};
        n.harmonic = static_cast<int>(ex_to<numeric>(k).to_long());
        n.sine = sine;
        return add_node(n, e);
    }
    // sin/cos(a + s): a the constant part, s = O(small). The terms that are
    // constants go to a directly; the others x contribute x_0 to a.
    ex a = 0, rest = 0;
    for (const ex& term : is_a<add>(arg) ? arg : ex(lst{arg})) (is_constant(term) ? a : rest) += term;
    int s = -1;
    const ex x0 = split(rest, sine ? "sin" : "cos", e, s);
    a = normal(a + x0);
    int sin_node = -1, cos_node = -1;
    auto found = trig_.find(s);
    if (found != trig_.end()) {
        std::tie(sin_node, cos_node) = found->second;
    } else {
        nodes_.push_back(GraphNode{NodeOp::Sin, {s}});
        sin_node = static_cast<int>(nodes_.size()) - 1;
        nodes_.push_back(GraphNode{NodeOp::Cos, {s}});
        cos_node = static_cast<int>(nodes_.size()) - 1;
        nodes_[static_cast<std::size_t>(sin_node)].partner = cos_node;
        nodes_[static_cast<std::size_t>(cos_node)].partner = sin_node;
        trig_[s] = {sin_node, cos_node};
    }
    if (a.is_zero()) return sine ? sin_node : cos_node;
    // sin(a+s) = sin a cos s + cos a sin s;  cos(a+s) = cos a cos s - sin a sin s
    const ex ca = sine ? sin(a) : cos(a), sa = sine ? cos(a) : -sin(a);
    GraphNode sum{NodeOp::Add};
    if (!ca.is_zero()) sum.args.push_back(scale_node(ca, cos_node));
    if (!sa.is_zero()) sum.args.push_back(scale_node(sa, sin_node));
    return add_node(sum, e);
}

ex ExpressionGraph::linear_coefficient(const ex& expr, int function, int derivative) const {
    const ex sym = model_.derivative_symbol(model_.functions()[static_cast<std::size_t>(function)].name, derivative);
    ex d = expr.diff(ex_to<symbol>(sym));
    try {
        d = d.subs(model_.small() == 0).subs(zero_order_);
    } catch (const std::overflow_error&) {
        throw ModelError(model_.source() + ": division by zero at the zero-order solution in " +
                         model_.user_string(expr));
    } catch (const pole_error&) {
        throw ModelError(model_.source() + ": division by zero at the zero-order solution in " +
                         model_.user_string(expr));
    }
    return normal(model_.angles_to_tangent(d));
}

HarmonicOperator ExpressionGraph::harmonic_operator() const {
    const Model& m = model_;
    std::vector<int> unknowns;
    for (std::size_t f = 0; f < m.functions().size(); ++f)
        if (m.functions()[f].unknown) unknowns.push_back(static_cast<int>(f));
    std::vector<ex> rows = equation_ex_;
    std::vector<TunedRow> tunings;
    for (const auto& t : m.tunings()) {
        tunings.push_back(
            TunedRow{static_cast<int>(rows.size()), m.function_index(t.function), t.min_harmonic, t.output});
        rows.push_back(output_expression(t.output));
    }
    LinearCoefficients coefficients(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        coefficients[r].resize(m.functions().size());
        for (std::size_t f = 0; f < m.functions().size(); ++f)
            for (int d = 0; d <= m.max_derivative(m.functions()[f].name); ++d) {
                const ex c = linear_coefficient(rows[r], static_cast<int>(f), d);
                // Harmonic balance needs a constant-coefficient zero-order operator.
                if (c.has(m.tau())) {
                    const std::string where = r < equation_ex_.size()
                                                  ? m.source() + ":" + std::to_string(m.equation_line(r)) +
                                                        ": equation " + std::to_string(r + 1)
                                                  : m.source() + ": output " + tunings[r - equation_ex_.size()].output;
                    const std::string name = m.functions()[f].name + std::string(static_cast<std::size_t>(d), '\'');
                    throw ModelError(where + ": at order 0 the coefficient of " + name + " depends on tau (" +
                                     m.user_string(c) +
                                     "); the zero-order operator must have constant coefficients, "
                                     "so terms in tau need a factor of the small parameter " +
                                     m.user_string(m.small()));
                }
                coefficients[r][f].push_back(c);
            }
    }
    return HarmonicOperator(std::move(coefficients), equation_ex_.size(), std::move(unknowns), std::move(tunings));
}

std::vector<bool> ExpressionGraph::dependencies(int root) const {
    std::vector<bool> mask(nodes_.size(), false);
    std::vector<int> stack{root};
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        if (mask[static_cast<std::size_t>(i)]) continue;
        mask[static_cast<std::size_t>(i)] = true;
        const GraphNode& n = nodes_[static_cast<std::size_t>(i)];
        for (int a : n.args) stack.push_back(a);
        if (n.partner >= 0) stack.push_back(n.partner);
    }
    return mask;
}

}  // namespace bristlebot
