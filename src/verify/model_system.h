// ModelSystem: a model file's own equations as a first-order ODE, for
// verification by direct integration. At load, the equations are solved
// once, symbolically, for the highest tau-derivative of every unknown (an
// unknown that appears without derivatives is solved for itself: it is
// algebraic, like the normal force of the forced bristle-bot). They must
// enter linearly, with a matrix that is not identically singular; then
//     x^(m) = F(x, x', ..., x^(m-1), tau, eta, parameters, given functions)
// and the state is every unknown with its derivatives below the highest.
// F is compiled to Bytecode (numerics/bytecode.h), so the numerics layer
// integrates it without GiNaC. Given (ansatz) functions enter as inputs:
// instantiate() fills them with their series truncated at order K.
//
// A resonant model's unknown constants (Model::constants: a frequency, a
// characteristic value) are unknowns of the integration too: they follow
// the state in the program's inputs, with rate 0 (c' = 0), so that the
// shooting of numerics/resonant_orbit.h finds them with the orbit and the
// variational equations differentiate with respect to them.
//
// This file is the one adapter between the Model API and verification.
#pragma once

#include "engine/derivation.h"
#include "numerics/compiled_system.h"

#include <ginac/ginac.h>

#include <memory>
#include <string>
#include <vector>

namespace bristlebot::verify {

class ModelSystem {
public:
    // Throws ModelError (in the model's names) if the equations cannot be
    // solved for the highest derivatives.
    explicit ModelSystem(std::shared_ptr<const Model> model);

    struct StateEntry {
        std::string function;
        int derivative;
    };
    const Model& model() const { return *model_; }
    // The state components, in program order.
    const std::vector<StateEntry>& state() const { return state_; }
    // The unknown constants, in model order: program inputs (and state of
    // the compiled system) after the state, with rate 0.
    const std::vector<std::string>& constants() const { return constants_; }
    // state().size() + constants().size(): the compiled system's dimension.
    std::size_t dimension() const { return state_.size() + constants_.size(); }
    // Whether the rates are linear and homogeneous in the state (a linear
    // eigenproblem such as Mathieu's: the orbit's scale is free, and at the
    // right constants the monodromy matrix has the multiplier 1).
    bool linear_in_state() const { return linear_; }
    // Unknowns that enter without derivatives (results after dx/dtau).
    const std::vector<std::string>& algebraic() const { return algebraic_; }
    // "x''", "w'", "n": what each equation was solved for.
    std::vector<std::string> solved_for() const;
    // The unknowns in model order.
    const std::vector<std::string>& unknowns() const { return unknowns_; }
    // Where unknown `name` is found: a state index, or dimension() + its
    // algebraic index (index into the program results after dx/dtau).
    std::size_t locate(const std::string& name) const;

    // The numeric system at the derivation's (fully numeric) point and
    // small parameter eta, given functions truncated at order K.
    CompiledRhs instantiate(const Derivation& d, double eta, int order) const;

    // Sum_{j<=order} eta^j of a series of the derivation, as doubles.
    static TrigSeries truncated(const Derivation& d, const std::string& name, double eta, int order);

    std::size_t program_size() const { return program_.code().size(); }

private:
    std::shared_ptr<const Model> model_;
    std::vector<StateEntry> state_;
    std::vector<std::string> algebraic_, unknowns_, constants_;
    bool linear_ = false;
    std::vector<std::pair<std::string, int>> tops_;   // solved-for derivative of each unknown
    std::vector<GiNaC::ex> parameter_symbols_;        // program inputs after tau, eta
    std::vector<std::pair<std::string, int>> given_;  // ansatz function, derivative (inputs after those)
    Bytecode program_;
};

}  // namespace bristlebot::verify
