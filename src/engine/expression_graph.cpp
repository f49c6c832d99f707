#include "engine/expression_graph.h"

#include "emit/canonical_print.h"

#include <sstream>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {
std::string str(const ex& e) {
    std::ostringstream s;
    s << e;
    return s.str();
}
}  // namespace

ExpressionGraph::ExpressionGraph(const Model& model) : model_(model) {
    for (std::size_t f = 0; f < model.functions.size(); ++f) {
        const auto& fn = model.functions[f];
        for (int m = 0; m <= std::max(2, model.max_derivative(fn.name)); ++m) {
            const ex sym = model.derivative_symbol(fn.name, m);
            function_symbols_.append(sym);
            ex value = 0;
            if (m == 0) value = fn.unknown ? fn.zero_order : fn.fixed_part.subs(model.small == 0);
            if (m == 0 && !fn.unknown && value.has(model.tau))
                throw std::runtime_error("ansatz " + fn.name + " must be constant at order 0");
            zero_order_[sym] = value;
        }
    }
    for (const ex& e : model.equations) {
        const ex rewritten = model.angles_to_tangent(e);
        equation_ex_.push_back(rewritten);
        equations_.push_back(compile(rewritten));
    }
    for (const auto& o : model.outputs) {
        const ex rewritten = model.angles_to_tangent(o.expression);
        output_ex_[o.name] = rewritten;
        outputs_[o.name] = compile(rewritten);
    }
    for (std::size_t f = 0; f < model.functions.size(); ++f)
        if (!model.functions[f].unknown) ansatz_[static_cast<int>(f)] = compile(model.functions[f].fixed_part);
}

int ExpressionGraph::output(const std::string& name) const {
    auto it = outputs_.find(name);
    if (it == outputs_.end()) throw std::runtime_error("no output named " + name);
    return it->second;
}

const ex& ExpressionGraph::output_expression(const std::string& name) const {
    auto it = output_ex_.find(name);
    if (it == output_ex_.end()) throw std::runtime_error("no output named " + name);
    return it->second;
}

int ExpressionGraph::ansatz(int function) const {
    auto it = ansatz_.find(function);
    return it == ansatz_.end() ? -1 : it->second;
}

bool ExpressionGraph::is_constant(const ex& e) const {
    if (e.has(model_.small) || e.has(model_.tau)) return false;
    for (const ex& s : function_symbols_)
        if (e.has(s)) return false;
    return true;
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

int ExpressionGraph::compile(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    if (is_constant(e)) return add_node(GraphNode{NodeOp::Constant, {}, e}, e);
    if (e.is_equal(model_.small)) return add_node(GraphNode{NodeOp::Small}, e);
    if (is_a<symbol>(e)) {
        for (std::size_t f = 0; f < model_.functions.size(); ++f)
            for (int m = 0; m <= std::max(2, model_.max_derivative(model_.functions[f].name)); ++m)
                if (e.is_equal(model_.derivative_symbol(model_.functions[f].name, m))) {
                    GraphNode n{NodeOp::Function};
                    n.function = static_cast<int>(f);
                    n.derivative = m;
                    return add_node(n, e);
                }
        throw std::runtime_error("unexpected symbol " + str(e));
    }
    if (is_a<add>(e)) {
        GraphNode n{NodeOp::Add};
        ex constant = 0;
        // Operands in canonical order, not GiNaC's hash order: floating rings
        // then group sums and products the same way on every run.
        for (const ex& term : canonical_operands(e)) {
            if (is_constant(term)) constant += term;
            else n.args.push_back(compile(term));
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
        const ex expo = e.op(1);
        if (!is_a<numeric>(expo) || !ex_to<numeric>(expo).is_pos_integer())
            throw std::runtime_error("only positive integer powers of non-constant terms are supported: " + str(e));
        long p = ex_to<numeric>(expo).to_long();
        const int base = compile(e.op(0));
        int result = -1, square = base;
        while (p > 0) {  // binary powering
            if (p & 1) result = result < 0 ? square : product(result, square);
            p >>= 1;
            if (p > 0) square = product(square, square);
        }
        memo_[e] = result;
        return result;
    }
    if (is_ex_the_function(e, sin)) return compile_trig(e, true);
    if (is_ex_the_function(e, cos)) return compile_trig(e, false);
    throw std::runtime_error("unsupported term in the model: " + str(e));
}

int ExpressionGraph::compile_trig(const ex& e, bool sine) {
    const ex arg = expand(e.op(0));
    // cos(k tau), sin(k tau): the forcing harmonics.
    const ex k = arg.coeff(model_.tau, 1);
    if (is_a<numeric>(k) && ex_to<numeric>(k).is_pos_integer() && arg.is_equal(expand(k * model_.tau))) {
        GraphNode n{NodeOp::Harmonic};
        n.harmonic = static_cast<int>(ex_to<numeric>(k).to_long());
        n.sine = sine;
        return add_node(n, e);
    }
    // sin/cos(a + s): a constant, s = O(small).
    ex a = 0, s = 0;
    for (const ex& term : is_a<add>(arg) ? arg : ex(lst{arg})) (is_constant(term) ? a : s) += term;
    if (arg.has(model_.tau) || !s.subs(model_.small == 0).is_zero())
        throw std::runtime_error("sin/cos argument must be k*tau or constant + O(small): " + str(arg));
    const int sarg = compile(s);
    int sin_node = -1, cos_node = -1;
    const ex key_s = sin(s), key_c = cos(s);
    auto found = memo_.find(key_s);
    if (found != memo_.end()) {
        sin_node = found->second;
        cos_node = nodes_[static_cast<std::size_t>(sin_node)].partner;
    } else {
        GraphNode ns{NodeOp::Sin, {sarg}}, nc{NodeOp::Cos, {sarg}};
        sin_node = add_node(ns, key_s);
        cos_node = add_node(nc, key_c);
        nodes_[static_cast<std::size_t>(sin_node)].partner = cos_node;
        nodes_[static_cast<std::size_t>(cos_node)].partner = sin_node;
    }
    if (a.is_zero()) return sine ? sin_node : cos_node;
    // sin(a+s) = sin a cos s + cos a sin s;  cos(a+s) = cos a cos s - sin a sin s
    const ex ca = sine ? sin(a) : cos(a), sa = sine ? cos(a) : -sin(a);
    GraphNode sum{NodeOp::Add};
    sum.args.push_back(add_node(GraphNode{NodeOp::Scale, {cos_node}, ca}, ca * key_c));
    sum.args.push_back(add_node(GraphNode{NodeOp::Scale, {sin_node}, sa}, sa * key_s));
    return add_node(sum, e);
}

ex ExpressionGraph::linear_coefficient(const ex& expr, int function, int derivative) const {
    const ex sym = model_.derivative_symbol(model_.functions[static_cast<std::size_t>(function)].name, derivative);
    ex d = expr.diff(ex_to<symbol>(sym));
    d = d.subs(model_.small == 0).subs(zero_order_);
    return normal(model_.angles_to_tangent(d));
}

}  // namespace bristlebot

namespace bristlebot {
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
