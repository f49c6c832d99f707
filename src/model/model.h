// Model: a perturbation problem as data, read from a .model file under
// derivations/. It names the small parameter, the parameters and their
// ranges, the unknown periodic functions of tau with their constant
// zero-order values, the ansatz functions, the equations (each EXPR = 0),
// the outputs, and the tuning conditions. Nothing in the engine is
// specific to one model: it only reads this structure.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bristlebot {

struct Parameter {
    std::string name;
    GiNaC::realsymbol symbol;
    bool positive = false;  // range (0, inf); otherwise any real
};

// An angle parameter the model uses through sin/cos of (angle + small);
// the engine rewrites everything in terms of tan(angle).
struct AngleParameter {
    std::string name;
    GiNaC::realsymbol symbol, sin_symbol, cos_symbol, tan_symbol;
};

// A 2pi-periodic function of tau: an unknown (solved for) or an ansatz
// (given; optionally with tuned harmonics).
struct FunctionDecl {
    std::string name;
    bool unknown = true;
    GiNaC::ex zero_order;  // unknowns: constant value at order 0
    GiNaC::ex fixed_part;  // ansatz: expression in the small parameter and tau
};

struct Output {
    std::string name;
    GiNaC::ex expression;
};

// At every order, harmonics k >= min_harmonic of `function` are unknowns,
// fixed by requiring harmonics k >= min_harmonic of `output` to vanish.
struct Tuning {
    std::string function;
    std::string output;
    int min_harmonic = 2;
};

struct Reversal {
    std::string parameter;      // the parameter solved for (omega)
    GiNaC::ex at;               // its leading-order value
    std::string eliminated;     // parameter replaced by ...
    GiNaC::ex elimination;      // ... this expression
    std::string elimination_text;  // as written in the model file
};

class Model {
public:
    static Model from_file(const std::string& path);
    static Model from_text(const std::string& text, const std::string& source_name);

    std::string name, title;
    GiNaC::realsymbol small{"eta"};
    GiNaC::realsymbol tau{"tau"};
    std::vector<Parameter> parameters;
    std::vector<AngleParameter> angles;
    std::vector<FunctionDecl> functions;
    std::vector<GiNaC::ex> equations;
    std::vector<Output> outputs;
    std::vector<Tuning> tunings;
    std::optional<std::string> velocity;
    std::optional<std::string> forcing;
    GiNaC::ex forcing_scale = 1;
    std::optional<Reversal> reversal;

    // The symbol standing for the m-th tau-derivative of function `name`
    // (m = 0: the function itself).
    const GiNaC::realsymbol& derivative_symbol(const std::string& name, int m) const;
    int max_derivative(const std::string& name) const;
    const FunctionDecl* function(const std::string& name) const;
    int function_index(const std::string& name) const;
    const Output* output(const std::string& name) const;
    // A parameter or angle tangent symbol by user-facing name, or nullptr.
    const GiNaC::realsymbol* parameter_symbol(const std::string& name) const;
    // All symbols by name (parameters, angle symbols, functions, small, tau).
    const std::map<std::string, GiNaC::ex>& symbols() const { return table_; }

    // Rewrites sin/cos(angle + x) by the addition theorems and then sin/cos
    // of the angle by its tangent, so expressions depend on angles only
    // through tan. Throws if an angle survives other than through tan.
    GiNaC::ex angles_to_tangent(const GiNaC::ex& e) const;

    // Names from the statements `errata NAME`, in file order: the
    // applications (src/app/) whose errata and notation the outputs of
    // this model carry. The model layer does not interpret them.
    const std::vector<std::string>& errata() const { return errata_; }

private:
    std::vector<std::string> errata_;
    std::map<std::string, GiNaC::ex> table_;
    std::map<std::pair<std::string, int>, GiNaC::realsymbol> derivatives_;
    GiNaC::ex parse(const std::string& text);
    friend class ModelReader;
};

}  // namespace bristlebot
