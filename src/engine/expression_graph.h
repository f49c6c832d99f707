// ExpressionGraph: the model's equations and outputs compiled into a DAG
// whose nodes are power series in the small parameter with trigonometric
// polynomial coefficients. Common subexpressions share a node. Constants
// stay GiNaC expressions of the parameters until a coefficient ring turns
// them into its elements, so one graph serves every ring.
#pragma once

#include "model/model.h"

#include <ginac/ginac.h>

#include <map>
#include <string>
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
};

struct GraphNode {
    NodeOp op;
    std::vector<int> args;
    GiNaC::ex value = 0;   // Constant, Scale
    int function = -1;     // Function: index into Model::functions
    int derivative = 0;    // Function: order of the tau-derivative
    int harmonic = 0;      // Harmonic: k
    bool sine = false;     // Harmonic: sin (true) or cos
    int partner = -1;      // Sin <-> Cos
};

class ExpressionGraph {
public:
    explicit ExpressionGraph(const Model& model);

    const std::vector<GraphNode>& nodes() const { return nodes_; }
    // Roots, in model order.
    const std::vector<int>& equations() const { return equations_; }
    int output(const std::string& name) const;
    int ansatz(int function) const;  // root of an ansatz's fixed part, or -1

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

private:
    int compile(const GiNaC::ex& e);
    int add_node(GraphNode n, const GiNaC::ex& key);
    bool is_constant(const GiNaC::ex& e) const;
    int product(int a, int b);
    int compile_trig(const GiNaC::ex& e, bool sine);

    const Model& model_;
    std::vector<GraphNode> nodes_;
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;
    std::map<std::pair<int, int>, int> products_;
    std::vector<int> equations_;
    std::vector<GiNaC::ex> equation_ex_;
    std::map<std::string, int> outputs_;
    std::map<std::string, GiNaC::ex> output_ex_;
    std::map<int, int> ansatz_;
    GiNaC::exmap zero_order_;
    GiNaC::lst function_symbols_;
};

}  // namespace bristlebot
