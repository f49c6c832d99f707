// ParameterPoint: the values a user fixes with --at NAME=VALUE,... Values
// are exact: "3/2" and "0.25" (= 1/4) are rationals. Parameters left out
// stay symbols, except that the model's relation (reversal statement, for
// the bristle-bot xi = lambda*omega^2) fills in the eliminated parameter
// when it is left out, or solves for the other one when only it is given.
// An angle may be given directly (radians) or through its tangent; the
// derivation then keeps the tangent as a symbol and only the decimal
// values use tan(angle).
#pragma once

#include "model/model.h"

#include <ginac/ginac.h>

#include "base/errors.h"

#include <string>
#include <vector>

namespace bristlebot {

struct ParameterEntry {
    std::string name;
    GiNaC::ex value;    // exact
    std::string origin; // "given", "derived from ..."
};

class ParameterPoint {
public:
    ParameterPoint() = default;
    static ParameterPoint parse(const std::string& spec, const Model& model);

    // Exact substitutions symbol -> value for the derivation.
    const GiNaC::exmap& substitutions() const { return exact_; }
    // Substitutions for decimal values (adds tan(angle) for given angles).
    const GiNaC::exmap& numeric_substitutions() const { return numeric_; }
    // True if every model parameter has a (decimal) value.
    bool all_numeric() const { return all_numeric_; }
    const std::vector<ParameterEntry>& entries() const { return entries_; }
    bool empty() const { return entries_.empty(); }
    bool has(const std::string& name) const;

private:
    GiNaC::exmap exact_, numeric_;
    std::vector<ParameterEntry> entries_;
    bool all_numeric_ = false;
};

// An exact rational from "3/2", "-1/3", "0.25", "1e-3"; UsageError otherwise.
GiNaC::numeric parse_exact_number(const std::string& text, const std::string& what);

}  // namespace bristlebot
