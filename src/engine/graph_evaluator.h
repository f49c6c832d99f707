// GraphEvaluator<Ring>: evaluates an ExpressionGraph as truncated power
// series, one order at a time ("online"): coefficient j of every node is
// computed from coefficients 0..j of its arguments, so the solver can fix
// the order-j unknowns between two evaluations of order j.
#pragma once

#include "engine/expression_graph.h"
#include "series/trig_poly.h"

#include <vector>

namespace bristlebot {

template <class Ring>
class GraphEvaluator {
public:
    using Poly = TrigPoly<Ring>;
    // functions[f][j]: coefficient of small^j of model function f.
    using FunctionSeries = std::vector<std::vector<Poly>>;

    GraphEvaluator(const ExpressionGraph& graph, const Ring& ring) : graph_(graph) {
        const auto& nodes = graph.nodes();
        constants_.resize(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const GraphNode& n = nodes[i];
            if (n.op == NodeOp::Constant || n.op == NodeOp::Scale) constants_[i] = ring.constant(n.value);
            if (n.op == NodeOp::Harmonic) {
                // cos k tau -> X_k = 1/2;  sin k tau -> X_k = -i/2
                constants_[i] = ring.constant(n.sine ? -GiNaC::I / 2 : GiNaC::ex(1) / 2);
            }
        }
        coefficients_.resize(nodes.size());
        ring_ = &ring;
    }

    // Computes coefficient j of every node (j must be the next order, or
    // the last one again, which is then recomputed). With `only`, just the
    // nodes a given root depends on (see ExpressionGraph::dependencies).
    void evaluate(std::size_t j, const FunctionSeries& functions, const std::vector<bool>* only = nullptr) {
        const auto& nodes = graph_.nodes();
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (only && !(*only)[i]) continue;
            auto& c = coefficients_[i];
            if (c.size() <= j) c.resize(j + 1);
            c[j] = compute(nodes[i], i, j, functions);
        }
    }

    // Adds to coefficient j (j >= 1) of every node the change caused by the
    // order-j function increments `delta`. Order j of a product a*b involves
    // the order-j coefficients of a and b only through a_j b_0 + a_0 b_j, and
    // of sin/cos(s) only through s_j cos(s)_0 (sin(s)_0 = 0), so the
    // correction costs one product with an order-0 coefficient per node
    // instead of a second full evaluation.
    void correct(std::size_t j, const FunctionSeries& delta) {
        const auto& nodes = graph_.nodes();
        std::vector<Poly> d(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const GraphNode& n = nodes[i];
            Poly& r = d[i];
            switch (n.op) {
                case NodeOp::Constant:
                case NodeOp::Small:
                case NodeOp::Harmonic:
                case NodeOp::Cos:
                    break;
                case NodeOp::Function: {
                    const auto& f = delta[static_cast<std::size_t>(n.function)];
                    if (j < f.size()) r = f[j].derivative(n.derivative);
                    break;
                }
                case NodeOp::Add:
                    for (int a : n.args) r += d[static_cast<std::size_t>(a)];
                    break;
                case NodeOp::Scale:
                    r = d[static_cast<std::size_t>(n.args[0])].scaled(constants_[i]);
                    break;
                case NodeOp::Mul:
                    r.add_product(d[static_cast<std::size_t>(n.args[0])], arg(n.args[1], 0));
                    r.add_product(arg(n.args[0], 0), d[static_cast<std::size_t>(n.args[1])]);
                    break;
                case NodeOp::Sin:
                    r.add_product(d[static_cast<std::size_t>(n.args[0])], arg(n.partner, 0));
                    break;
            }
            r.trim();
            if (!r.empty()) {
                coefficients_[i][j] += r;
                coefficients_[i][j].trim();
            }
        }
    }

    const Poly& coefficient(int node, std::size_t j) const {
        return coefficients_[static_cast<std::size_t>(node)][j];
    }

private:
    Poly compute(const GraphNode& n, std::size_t self, std::size_t j, const FunctionSeries& functions) {
        Poly r;
        switch (n.op) {
            case NodeOp::Constant:
                if (j == 0) r.at(0) = constants_[self];
                break;
            case NodeOp::Small:
                if (j == 1) r.at(0) = ring_->rational(1, 1);
                break;
            case NodeOp::Harmonic:
                if (j == 0) r.at(static_cast<std::size_t>(n.harmonic)) = constants_[self];
                break;
            case NodeOp::Function: {
                const auto& f = functions[static_cast<std::size_t>(n.function)];
                if (j < f.size()) r = f[j].derivative(n.derivative);
                break;
            }
            case NodeOp::Add:
                for (int a : n.args) r += arg(a, j);
                break;
            case NodeOp::Scale:
                r = arg(n.args[0], j).scaled(constants_[self]);
                break;
            case NodeOp::Mul:
                for (std::size_t i = 0; i <= j; ++i) r.add_product(arg(n.args[0], i), arg(n.args[1], j - i));
                break;
            case NodeOp::Sin:
            case NodeOp::Cos:
                r = sin_cos(n, j);
                break;
        }
        r.trim();
        return r;
    }

    // S = sin s, C = cos s with s_0 = 0: j S_j = sum_i i s_i C_{j-i},
    // j C_j = -sum_i i s_i S_{j-i}.
    Poly sin_cos(const GraphNode& n, std::size_t j) {
        Poly r;
        if (j == 0) {
            if (n.op == NodeOp::Cos) r.at(0) = ring_->rational(1, 1);
            return r;
        }
        const int other = n.partner;
        for (std::size_t i = 1; i <= j; ++i) {
            const Poly& s = arg(n.args[0], i);
            if (s.empty()) continue;
            r.add_product(s.scaled(ring_->rational(static_cast<long>(i), 1)), arg(other, j - i));
        }
        return r.scaled(ring_->rational(n.op == NodeOp::Sin ? 1 : -1, static_cast<long>(j)));
    }

    const Poly& arg(int node, std::size_t j) const {
        static const Poly empty;
        const auto& c = coefficients_[static_cast<std::size_t>(node)];
        return j < c.size() ? c[j] : empty;
    }

    const ExpressionGraph& graph_;
    const Ring* ring_ = nullptr;
    std::vector<typename Ring::Elem> constants_;
    std::vector<std::vector<Poly>> coefficients_;
};

}  // namespace bristlebot
