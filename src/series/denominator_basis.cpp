#include "series/denominator_basis.h"
#include "base/errors.h"
#include "model/canonical_print.h"
#include "series/irrational_constant.h"

#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {
// +1 or -1: the sign that makes p positive at a fixed generic point.
// GiNaC's factor() returns a factor or its negative at random (it uses
// random evaluation points), so the basis fixes the sign itself: the
// output must be byte-identical from run to run.
int canonical_sign(const ex& p) {
    std::map<std::string, ex> by_name;
    for (const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
        if (is_a<symbol>(*it)) by_name.emplace(ex_to<symbol>(*it).get_name(), *it);
    exmap point;
    static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};
    std::size_t i = 0;
    for (const auto& [name, s] : by_name) point[s] = numeric(primes[i % 15], 7 + static_cast<int>(i)), ++i;
    const ex v = p.subs(point).real_part();
    return is_a<numeric>(v) && ex_to<numeric>(v).is_negative() ? -1 : 1;
}
}  // namespace

std::size_t DenominatorBasis::index_of(const ex& p_in, bool& negated) {
    negated = false;
    const ex p = canonical_sign(p_in) < 0 ? expand(-p_in) : p_in;
    const bool flipped = !p.is_equal(p_in);
    negated = flipped;
    auto it = lookup_.find(p);
    if (it != lookup_.end()) return it->second;
    factors_.push_back(p);
    lookup_.emplace(p, factors_.size() - 1);
    return factors_.size() - 1;
}

const ex& DenominatorBasis::power(std::size_t i, unsigned e) {
    auto key = std::make_pair(i, e);
    auto it = powers_.find(key);
    if (it != powers_.end()) return it->second;
    ex value = e == 0 ? ex(1) : e == 1 ? factors_[i] : expand(this->power(i, e - 1) * factors_[i]);
    return powers_.emplace(key, value).first->second;
}

const Polynomial& DenominatorBasis::polynomial_power(std::size_t i, unsigned e) {
    auto key = std::make_pair(i, e);
    auto it = polynomial_powers_.find(key);
    if (it != polynomial_powers_.end()) return it->second;
    Polynomial value;
    if (e == 0) {
        fmpq_t one;
        fmpq_init(one);
        fmpq_one(one);
        value = Polynomial(one);
        fmpq_clear(one);
    } else if (e == 1) {
        value = Polynomial::from_ex(factors_[i], variables_);
    } else {
        value = polynomial_power(i, e - 1) * polynomial_power(i, 1);
    }
    return polynomial_powers_.emplace(key, std::move(value)).first->second;
}

ex DenominatorBasis::factorize(const ex& p, std::vector<unsigned>& exponents) {
    ex unit = 1;
    const ex f = GiNaC::factor(expand(p));
    const ex terms = is_a<mul>(f) ? f : ex(lst{f});
    auto take = [&](const ex& term) {
        ex base = term;
        long e = 1;
        if (is_a<GiNaC::power>(term) && is_a<numeric>(term.op(1))) {
            base = term.op(0);
            const numeric n = ex_to<numeric>(term.op(1));
            if (!n.is_pos_integer())
                throw IrrationalConstant("the constant 1/" + canonical_string(term) +
                                         " is not a rational function of the parameters");
            e = n.to_long();
        }
        if (is_a<numeric>(base)) {
            unit *= pow(base, e);
            return;
        }
        bool negated = false;
        const std::size_t i = index_of(expand(base), negated);
        if (negated && (e % 2 == 1)) unit = -unit;
        if (exponents.size() < factors_.size()) exponents.resize(factors_.size(), 0);
        exponents[i] += static_cast<unsigned>(e);
    };
    if (is_a<mul>(f)) {
        for (const ex& term : f) take(term);
    } else {
        take(f);
    }
    (void)terms;
    return unit;
}

}  // namespace bristlebot
