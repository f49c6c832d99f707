// ExpressionGraph: the model's equations and outputs compiled into a DAG
// whose nodes are power series in the small parameter with trigonometric
// polynomial coefficients. Common subexpressions share a node. Constants
// stay GiNaC expressions of the parameters until a coefficient ring turns
// them into its elements, so one graph serves every ring.
// An elementary function of a non-constant argument x is compiled by
// splitting x = x_0 + s, with x_0 its zero-order value (a constant: the
// parameters, the zero-order values of the unknowns and ansatz functions)
// and s = O(small) (a SmallPart node), and composing the Taylor series:
//   sin/cos(x_0 + s) by the addition theorems from sin s, cos s;
//   exp(x_0 + s) = exp(x_0) exp(s);
//   log(x_0 + s) = log(x_0) + log(1 + s/x_0)            (x_0 != 0);
//   (x_0 + s)^a  = x_0^a (1 + s/x_0)^a, a rational       (x_0 != 0),
// except positive integer powers, which are products (no condition);
// and the functions whose derivative is a polynomial in themselves or in x,
// as integrals of their derivative (an Integral node; F' = F'(x) x', F_0 = F(x_0)):
//   tanh x = tanh x_0 + int (1 - tanh^2 x) s',   tan x = tan x_0 + int (1 + tan^2 x) s',
//   atan x = atan x_0 + int s' / (1 + x^2),
//   sinh, cosh(x_0 + s) by the addition theorems from S = int C s', C = 1 + int S s'
//   (S = sinh s, C = cosh s).
#pragma once

#include "model/model.h"
#include "solve/harmonic_operator.h"

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace bristlebot {

enum class NodeOp {
    Constant,   // value, order 0 only
    Small,      // the small parameter: 1 at order 1
    Harmonic,   // cos(k tau) or sin(k tau), order 0 only
    Function,   // m-th tau-derivative of a model function
    Add,        // sum of args
    Scale,      // value * args[0]
    Mul,        // args[0] * args[1]
    Sin,        // sin(args[0]); args[0] has no order-0 term; partner is the Cos node
    Cos,        // cos(args[0]); partner is the Sin node
    SmallPart,  // args[0] without its order-0 coefficient
    Exp,        // exp(args[0]); args[0] has no order-0 term
    Log1p,      // log(1 + args[0]); args[0] has no order-0 term
    Pow1p,      // (1 + args[0])^value, value rational; args[0] has no order-0 term
    Integral,   // value + integral of args[0]' * partner d(small); args[0] has no order-0 term
};

struct GraphNode {
    explicit GraphNode(NodeOp o, std::vector<int> a = {}, GiNaC::ex v = 0)
        : op(o), args(std::move(a)), value(std::move(v)) {}
    NodeOp op;
    std::vector<int> args;
    GiNaC::ex value = 0;  // Constant, Scale; Pow1p: the exponent
    int function = -1;    // Function: index into Model::functions
    int derivative = 0;   // Function: order of the tau-derivative
    int harmonic = 0;     // Harmonic: k
    bool sine = false;    // Harmonic: sin (true) or cos
    int partner = -1;     // Sin <-> Cos; Integral: the integrand's factor (it may come later)
};

class ExpressionGraph {
public:
    explicit ExpressionGraph(const Model& model);

    const std::vector<GraphNode>& nodes() const { return nodes_; }
    // Roots, in model order.
    const std::vector<int>& equations() const { return equations_; }
    int output(const std::string& name) const;
    int ansatz(int function) const;  // root of an ansatz's fixed part, or -1
    // The function index of unknown constant c (Model::constants): after
    // the model's functions, so the evaluator's series of functions holds
    // the constants' series too.
    int constant_function(int c) const { return static_cast<int>(model_.functions().size()) + c; }
    std::size_t series_count() const { return model_.functions().size() + model_.constants().size(); }

    // The model expression (angles rewritten through the tangent, 'let's
    // substituted) of equation i / output `name`: the source for the
    // linearization and the independent residual check.
    const GiNaC::ex& equation_expression(std::size_t i) const { return equation_ex_[i]; }
    const GiNaC::ex& output_expression(const std::string& name) const;
    const Model& model() const { return model_; }

    // Mask of the nodes `root` depends on (itself included).
    std::vector<bool> dependencies(int root) const;

    // d expr / d f^{(m)} at the zero-order solution, as a constant.
    GiNaC::ex linear_coefficient(const GiNaC::ex& expr, int function, int derivative) const;
    // The model linearized at its zero-order solution (rows: the equations,
    // then the tuned outputs), as the harmonic solver needs it.
    HarmonicOperator harmonic_operator() const;
    // The value of a constant-coefficient expression at order 0.
    GiNaC::ex zero_order_value(const GiNaC::ex& e) const;

private:
    int compile(const GiNaC::ex& e);
    int add_node(GraphNode n, const GiNaC::ex& key);
    bool is_constant(const GiNaC::ex& e) const;
    int product(int a, int b);
    int compile_trig(const GiNaC::ex& e, bool sine);
    int compile_power(const GiNaC::ex& e);
    int compile_exp_log(const GiNaC::ex& e, bool is_log);
    int compile_integral_function(const GiNaC::ex& e);
    int integral(int small_part, const GiNaC::ex& start);
    int add2(int a, int b);
    // x = x0 + s: x0 (returned) and the node of s.
    GiNaC::ex split(const GiNaC::ex& x, const char* what, const GiNaC::ex& whole, int& small_node);
    int constant_node(const GiNaC::ex& value);
    int scale_node(const GiNaC::ex& factor, int arg);
    int unary(NodeOp op, int arg, const GiNaC::ex& value = 0);
    [[noreturn]] void fail(const std::string& what) const;

    const Model& model_;
    std::vector<GraphNode> nodes_;
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;
    std::map<std::pair<int, int>, int> products_;
    std::map<std::tuple<int, int, std::string>, int> unary_;  // (op, arg, value) -> node
    std::map<int, std::pair<int, int>> trig_;                 // s node -> (sin s, cos s)
    std::map<int, std::pair<int, int>> hyperbolic_;           // s node -> (sinh s, cosh s)
    std::vector<int> equations_;
    std::vector<GiNaC::ex> equation_ex_;
    std::map<std::string, int> outputs_;
    std::map<std::string, GiNaC::ex> output_ex_;
    std::map<int, int> ansatz_;
    GiNaC::exmap zero_order_;
    GiNaC::lst function_symbols_;
    std::string context_;  // "FILE:LINE: " of the statement being compiled, for messages
};

}  // namespace bristlebot
