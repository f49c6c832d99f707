// The expression grammar of the model language (docs/models.md,
// "Expressions"), read by a parser of its own: a function table that holds
// only the language's functions, so that GiNaC's table (zeta, beta, psi, S,
// H, G, Li, ...) never leaks into the user's vocabulary, and checks that
// see every operation as written, before GiNaC's evaluation can turn it
// into something else (sqrt(-1) into I, log(-2) into log(2) + I*Pi).
//
//   sum     := product (('+' | '-') product)*
//   product := signed (('*' | '/') signed)*
//   signed  := ('+' | '-')* power              (a run of signs: a loop, not recursion)
//   power   := atom ('^' exponent)?            exponent: N, -N, (N), (-N), (P/Q), (-P/Q)
//   atom    := integer | NAME | NAME'... | FUNCTION '(' sum ')' | '(' sum ')'
//
// Each node is checked once, when it is built, from operands already
// checked: an expression that shares subexpressions (a chain of `let`s)
// costs its DAG, not its tree. The checks: tau only as sin(k*tau) or
// cos(k*tau) with an integer k (cos(-3*tau) = cos(3*tau)); rational
// exponents within the limits; log and fractional powers of a constant only
// where the constant is not provably non-positive (a number must be
// positive; a parameter expression must not be provably negative:
// sqrt(-a) with a > 0 is refused); the number of tree nodes the expression
// stands for (the size GiNaC's tree-walking operations meet) within
// max_expression_tree_size.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace bristlebot {

// Tree nodes of one expression with its 'let's substituted: the size the
// tree-walking operations of the later stages (GiNaC's has, diff, expand)
// meet, however much the DAG shares (docs/models.md, "Limits").
constexpr std::size_t max_expression_tree_size = 200000;

// The functions the language knows, in the order its messages list them.
const std::vector<std::string>& language_functions();
// The names a model may not declare: the language's functions, its
// constants (Pi, and pi, I, Euler, Catalan, which must never be read as
// numbers) and tau.
const std::set<std::string>& reserved_names();

// The sign of a constant expression that holds for every admissible
// parameter value: +1 (> 0), -1 (< 0) or 0 (not decided). `positive`
// tells which symbols are declared > 0.
int provable_sign(const GiNaC::ex& e, const std::function<bool(const GiNaC::ex&)>& positive);

// A constant under log or a fractional power whose sign the declared
// ranges do not decide (log(b), sqrt(b) with `parameter b real`): the model
// is real only where argument > 0 (log) or >= 0 (a fractional power), which
// every numeric point must satisfy (model/parameter_point.cpp checks it).
struct RealCondition {
    GiNaC::ex argument;
    bool strict = false;   // > 0 (log) rather than >= 0
    std::string written;   // log(b), sqrt(b), b^(1/3): as the messages show it
};

struct ExpressionContext {
    // The value of NAME written with `primes` primes (f' is primes = 1);
    // throws (via fail) for a name that is not declared.
    std::function<GiNaC::ex(const std::string& name, std::size_t primes)> name;
    // Whether a symbol is a parameter declared > 0.
    std::function<bool(const GiNaC::ex&)> positive;
    // Whether a symbol varies: a function of tau (or a derivative) or the small parameter.
    std::function<bool(const GiNaC::ex&)> variable;
    // Reports a defect of the expression (the text is appended); never returns.
    std::function<void(const std::string&)> fail;
    GiNaC::ex tau;
    int* max_harmonic = nullptr;  // raised to the highest k of sin/cos(k*tau) read
    std::vector<RealCondition>* real_conditions = nullptr;  // appended to, when given
};

// Reads `text` as one expression of the language.
GiNaC::ex read_expression(const std::string& text, const ExpressionContext& context);

}  // namespace bristlebot
