// The shared walker of the formula exports (sympy_export, mathematica_export,
// matlab_export): every scalar coefficient of a Derivation, in one fixed
// order (the C++ export's `entries` table), and one printer of GiNaC
// expressions into the syntax of another system. Terms and factors are
// printed in the canonical order of canonical_print.h, so an export is
// byte-identical on every run; numbers stay exact where the target has
// exact numbers (sympy Rational, Wolfram 3/4).
#pragma once

#include "engine/derivation.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace bristlebot {

// One scalar coefficient of a Derivation. For kind Series: series `series`,
// order j, harmonic k, cosine or sine part; for the lists (MeanVelocity,
// ForcingAmplitude, EtaOfR0, OmegaInv) index j; Rho and Phi are scalars.
struct CoefficientEntry {
    enum class Kind { Series, MeanVelocity, ForcingAmplitude, EtaOfR0, OmegaInv, Rho, Phi };
    Kind kind = Kind::Series;
    std::string series;
    int j = 0, k = 0;
    bool cosine = true;
    std::string name;  // flat identifier, e.g. theta_2_sin_2, mean_velocity_2, rho
    GiNaC::ex value;
};

// Every coefficient: the harmonics of each series (series_names order, then
// j, k, cos before sin; sin only for k > 0), then mean_velocity_j,
// forcing_amplitude_j, eta_of_r0_j, omega_inv_p, rho, phi.
std::vector<CoefficientEntry> coefficient_entries(const Derivation& d);

// A symbol the derivation left free: a parameter without a value at the
// point, or an angle's tangent; `positive` from the parameter's range.
struct FreeParameter {
    std::string name;
    GiNaC::ex symbol;
    bool positive = false;
};
std::vector<FreeParameter> free_parameters(const Derivation& d);

// The command that writes this export again: `bristlebot export --model M
// --order K [--at given values] OUTPUT` (OUTPUT e.g. "--sympy FILE.py").
std::string regenerate_command(const Derivation& d, const std::string& output);

// How a target system spells an expression.
struct FormulaSyntax {
    std::string times = "*", divide = "/", power = "^";
    std::string open_call = "(", close_call = ")";
    // A rational number that is not an integer, e.g. "Rational(3, 4)" or "(3/4)".
    std::function<std::string(const GiNaC::numeric&)> fraction;
    // GiNaC function name -> target name (sqrt is a power 1/2 in GiNaC and
    // is spelled through `sqrt`).
    std::map<std::string, std::string> functions;
    std::string sqrt = "sqrt", pi = "pi";
    bool atan2_x_first = false;  // Wolfram ArcTan[x, y] = atan2(y, x)
    // Name of a symbol in the target (Python keywords, Wolfram's lack of '_').
    std::function<std::string(const std::string&)> symbol;
};

// e in the target syntax; throws InternalError for what the syntax cannot
// express (a function without a target name, a floating-point number).
std::string formula(const GiNaC::ex& e, const FormulaSyntax& syntax);

}  // namespace bristlebot
