// Model: a perturbation problem as data, read from a .model file (the
// language is documented in docs/models.md, "Language reference"). It names
// the small parameter, the parameters and their ranges, the unknown
// 2pi-periodic functions of tau with their constant zero-order values, the
// ansatz functions, the equations (each EXPR = 0), the outputs, the tuning
// conditions and an example parameter point. Nothing in the engine is
// specific to one model: it only reads this structure. A Model is
// immutable once loaded; every symbol it hands out (including the symbols
// of the tau-derivatives f', f'', ...) exists from the end of loading on.
#pragma once

#include "model/expression_reader.h"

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
    // Unknowns: the value at order 0, a trigonometric polynomial in tau
    // (parameters and numbers times cos/sin(k tau)); its non-constant
    // harmonics must lie in the kernel of the zero-order operator (see
    // Normalization).
    GiNaC::ex zero_order;
    GiNaC::ex fixed_part;  // ansatz: expression in the small parameter and tau
};

// An unknown constant c = c_0 + s c_1 + s^2 c_2 + ... (s the small
// parameter): a frequency, a characteristic value, a forcing level. Its
// coefficients are fixed by the solvability conditions of the resonant
// harmonics (Lindstedt-Poincare; docs/engine.md, "Resonance").
struct ConstantDecl {
    std::string name;
    GiNaC::realsymbol symbol;
    // c_0 as written in the file (parameters and numbers), when given
    // (`constant omega = 1`): c_j is then fixed at order j. Without a value
    // (`constant F`), c_0 is 0 as a starting value and c_j is fixed at
    // order j + 1: the constant must enter the model with a factor of the
    // small parameter (a forcing level, a detuning).
    GiNaC::ex zero_order;
    bool zero_order_given = true;
};

// Fixes one kernel component of `function` at every order: the
// coefficient of cos(k tau) (sine = false) or sin(k tau) (sine = true) is
// zero_order_value at order 0 and 0 at every order >= 1. Each harmonic a
// normalization names is a resonant harmonic (det L(k) = 0).
struct Normalization {
    std::string function;  // an unknown
    int harmonic = 1;      // k >= 0 (k = 0: the mean; then sine = false)
    bool sine = true;
    GiNaC::ex zero_order_value;  // parameters and numbers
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
    std::string parameter;         // the parameter solved for (omega)
    GiNaC::ex at;                  // its leading-order value
    std::string eliminated;        // parameter replaced by ...
    GiNaC::ex elimination;         // ... this expression
    std::string elimination_text;  // as written in the model file
};

// Bounds on what a model may ask for (docs/models.md, "Limits"): beyond them
// a model is rejected at load instead of exhausting time or memory.
struct ModelLimits {
    static constexpr long max_exponent = 100;              // |p|, |q| of x^(p/q)
    static constexpr long max_harmonic = 1000;             // k of sin(k*tau), cos(k*tau)
    static constexpr std::size_t max_statement = 1 << 20;  // characters of one statement
    static constexpr int max_nesting = 200;                // depth of parentheses
    static constexpr int max_derivative = 8;               // primes on one function
};

class Model {
public:
    // Throw ModelError ("FILE:LINE: what is wrong", one line) on any defect.
    static Model from_file(const std::string& path);
    static Model from_text(const std::string& text, const std::string& source_name);

    const std::string& name() const { return name_; }
    const std::string& title() const { return title_; }
    // The file (or name) the model was read from, for messages.
    const std::string& source() const { return source_; }
    const GiNaC::realsymbol& small() const { return small_; }
    const GiNaC::realsymbol& tau() const { return tau_; }
    const std::vector<Parameter>& parameters() const { return parameters_; }
    const std::vector<AngleParameter>& angles() const { return angles_; }
    const std::vector<FunctionDecl>& functions() const { return functions_; }
    const std::vector<GiNaC::ex>& equations() const { return equations_; }
    // Line of equation i in the model file (for messages).
    int equation_line(std::size_t i) const { return equation_lines_[i]; }
    const std::vector<Output>& outputs() const { return outputs_; }
    const std::vector<Tuning>& tunings() const { return tunings_; }
    // Unknown constants and the normalizations of the kernel components
    // (both empty for a model without resonance).
    const std::vector<ConstantDecl>& constants() const { return constants_; }
    const std::vector<Normalization>& normalizations() const { return normalizations_; }
    // Index of constant `name`, or -1.
    int constant_index(const std::string& name) const;
    // Whether the model declares resonant structure (constants or normalizations).
    bool resonant() const { return !constants_.empty() || !normalizations_.empty(); }
    const std::optional<std::string>& velocity() const { return velocity_; }
    const std::optional<std::string>& forcing() const { return forcing_; }
    const GiNaC::ex& forcing_scale() const { return forcing_scale_; }
    const std::optional<Reversal>& reversal() const { return reversal_; }
    // The `example` statement's parameter point, as NAME=VALUE,... text
    // (empty if the model declares none): used when --at is omitted.
    const std::string& example_point() const { return example_point_; }
    // Where the model is real: each log / fractional power of a constant
    // whose sign its parameters' ranges leave open (expression_reader.h).
    const std::vector<RealCondition>& real_conditions() const { return real_conditions_; }
    // Names from the statements `errata NAME`, in file order: the
    // applications (src/app/) whose errata and notation the outputs of
    // this model carry. The model layer does not interpret them.
    const std::vector<std::string>& errata() const { return errata_; }
    // The highest harmonic written in the model (k of sin/cos(k*tau)), 0 if none.
    int max_written_harmonic() const { return max_harmonic_; }

    // The symbol standing for the m-th tau-derivative of function `name`
    // (m = 0: the function itself), 0 <= m <= max_derivative(name).
    const GiNaC::realsymbol& derivative_symbol(const std::string& name, int m) const;
    // The highest derivative order with a symbol: max(2, highest in the model).
    int max_derivative(const std::string& name) const;
    const FunctionDecl* function(const std::string& name) const;
    int function_index(const std::string& name) const;
    const Output* output(const std::string& name) const;
    // Whether e (tau only in sin/cos(k tau)) is a sum of terms c, c cos(k tau),
    // c sin(k tau) with c free of tau.
    bool trigonometric_polynomial(const GiNaC::ex& e) const;
    // Its harmonics k -> (a_k, b_k), e = sum_k a_k cos(k tau) + b_k sin(k tau)
    // (b_0 = 0); zero harmonics omitted.
    std::map<int, std::pair<GiNaC::ex, GiNaC::ex>> harmonics_of(const GiNaC::ex& e) const;
    // A parameter or angle tangent symbol by user-facing name, or nullptr.
    const GiNaC::realsymbol* parameter_symbol(const std::string& name) const;
    // All symbols by name (parameters, angle symbols, functions, small, 'let's).
    const std::map<std::string, GiNaC::ex>& symbols() const { return table_; }

    // e printed in the user's names (f' for the derivative symbols), in
    // canonical (run-independent) order: for messages.
    std::string user_string(const GiNaC::ex& e) const;

    // Rewrites sin/cos(angle + x) by the addition theorems and then sin/cos
    // of the angle by its tangent, so expressions depend on angles only
    // through tan. Throws ModelError if an angle survives other than through tan.
    GiNaC::ex angles_to_tangent(const GiNaC::ex& e) const;

private:
    Model() = default;

    std::string name_, title_, source_;
    GiNaC::realsymbol small_{"eta"};
    GiNaC::realsymbol tau_{"tau"};
    std::vector<Parameter> parameters_;
    std::vector<AngleParameter> angles_;
    std::vector<FunctionDecl> functions_;
    std::vector<GiNaC::ex> equations_;
    std::vector<int> equation_lines_;
    std::vector<Output> outputs_;
    std::vector<Tuning> tunings_;
    std::vector<ConstantDecl> constants_;
    std::vector<Normalization> normalizations_;
    std::optional<std::string> velocity_;
    std::optional<std::string> forcing_;
    GiNaC::ex forcing_scale_ = 1;
    std::optional<Reversal> reversal_;
    std::string example_point_;
    std::vector<RealCondition> real_conditions_;
    std::vector<std::string> errata_;
    int max_harmonic_ = 0;
    std::map<std::string, GiNaC::ex> table_;
    // derivatives_[function name][m]
    std::map<std::string, std::vector<GiNaC::realsymbol>> derivatives_;
    friend class ModelReader;
};

}  // namespace bristlebot
