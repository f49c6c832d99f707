// The canonical text of a real symbolic-ring coefficient written straight
// from its FLINT form (issue 25): byte-identical to
// canonical_string(x.canonical().to_ex()) wherever it answers, without
// building the GiNaC expression. GiNaC's evaluation and the canonical
// printer (model/canonical_print) together give every coefficient the form
//   coeff * sorted factors,
// the numerator divided by its rational content with the sign of sum_sign,
// each basis factor likewise; the text is built from those rules here.
// Where GiNaC's form could depend on its internal term order (a lone power
// of a sum, which the printer does not sign-normalize) or on a merge of
// factors (a numerator equal to a basis factor, a monomial sharing a symbol
// with a basis factor), text() declines and the caller takes the GiNaC
// route. tests/series/coefficient_text compares both routes on the series
// of real models.
#pragma once

#include "series/rational_function.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bristlebot {

class CoefficientText {
public:
    // For the coefficients over `basis` (its variables as they are now).
    explicit CoefficientText(DenominatorBasis& basis);
    // False if some variable is not a plain symbol (a transcendental
    // constant or a stand-in for exp(m)): every text() then declines.
    bool usable() const { return usable_; }
    // The text of x (any real RationalFunction over this basis, reduced or
    // not), or nothing where the GiNaC route must decide.
    std::optional<std::string> text(const RationalFunction& x);

private:
    struct FactorText {
        bool ok = false;
        bool symbol = false;     // a plain symbol: printed as name^(-e)
        std::size_t variable = 0;
        std::string body;        // the primitive sum, sign-normalized, without parentheses
        std::size_t terms = 0;
        fmpq_t unit;             // factor = unit * (printed sum)
        FactorText() { fmpq_init(unit); }
        ~FactorText() { fmpq_clear(unit); }
        FactorText(const FactorText&) = delete;
        FactorText& operator=(const FactorText&) = delete;
    };
    const FactorText& factor(std::size_t i);

    DenominatorBasis& basis_;
    std::vector<std::string> names_;
    bool usable_ = true;
    std::map<std::size_t, FactorText> factors_;
};

}  // namespace bristlebot
