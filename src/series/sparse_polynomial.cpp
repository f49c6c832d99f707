#include "series/sparse_polynomial.h"

#include <cln/real.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace bristlebot {

using namespace GiNaC;

namespace {
constexpr unsigned kBits = 16;
using Key = SparsePolynomial::Key;

Key guard_mask() {
    Key m = 0;
    for (std::size_t i = 0; i < VariableSet::max_variables; ++i) m |= Key(1) << (i * kBits + kBits - 1);
    return m;
}

Key add_keys(Key a, Key b) {
    static const Key guards = guard_mask();
    const Key s = a + b;
    if (s & guards) throw std::runtime_error("polynomial degree above 32767 in one variable");
    return s;
}

struct KeyHash {
    std::size_t operator()(Key k) const {
        const std::uint64_t lo = static_cast<std::uint64_t>(k), hi = static_cast<std::uint64_t>(k >> 64);
        return std::hash<std::uint64_t>()(lo * 0x9E3779B97F4A7C15ull ^ hi);
    }
};
}  // namespace

std::size_t VariableSet::index_of(const ex& s) {
    for (std::size_t i = 0; i < vars_.size(); ++i)
        if (vars_[i].is_equal(s)) return i;
    if (vars_.size() == max_variables)
        throw std::runtime_error("more than 8 free symbols in one derivation are not supported");
    vars_.push_back(s);
    return vars_.size() - 1;
}

SparsePolynomial::SparsePolynomial(const cln::cl_N& constant) {
    if (!cln::zerop(constant)) terms_.emplace_back(0, constant);
}

SparsePolynomial SparsePolynomial::from_ex(const ex& e, VariableSet& vars) {
    std::unordered_map<Key, cln::cl_N, KeyHash> acc;
    auto monomial = [&](const ex& m) {
        cln::cl_N coeff = 1;
        Key key = 0;
        auto factor = [&](const ex& f) {
            if (is_a<numeric>(f)) {
                coeff = coeff * ex_to<numeric>(f).to_cl_N();
                return;
            }
            ex base = f;
            long p = 1;
            if (is_a<power>(f)) {
                base = f.op(0);
                if (!is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_pos_integer())
                    throw std::runtime_error("not a polynomial: negative or fractional power");
                p = ex_to<numeric>(f.op(1)).to_long();
            }
            if (!is_a<symbol>(base) && !is_a<function>(base) && !is_a<constant>(base))
                throw std::runtime_error("not an expanded polynomial");
            key = add_keys(key, Key(static_cast<std::uint64_t>(p)) << (vars.index_of(base) * kBits));
        };
        if (is_a<mul>(m))
            for (const ex& f : m) factor(f);
        else
            factor(m);
        auto it = acc.find(key);
        if (it == acc.end()) acc.emplace(key, coeff);
        else it->second = it->second + coeff;
    };
    if (is_a<add>(e))
        for (const ex& t : e) monomial(t);
    else if (!e.is_zero())
        monomial(e);
    SparsePolynomial r;
    for (auto& [k, c] : acc)
        if (!cln::zerop(c)) r.terms_.emplace_back(k, c);
    std::sort(r.terms_.begin(), r.terms_.end(), [](const Term& a, const Term& b) { return a.first < b.first; });
    return r;
}

ex SparsePolynomial::to_ex(const VariableSet& vars) const {
    exvector terms;
    terms.reserve(terms_.size());
    for (const auto& [k, c] : terms_) {
        ex m = numeric(c);
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const unsigned long p = static_cast<unsigned long>((k >> (i * kBits)) & ((Key(1) << kBits) - 1));
            if (p) m *= pow(vars.variable(i), static_cast<int>(p));
        }
        terms.push_back(m);
    }
    return add(terms);
}

bool SparsePolynomial::operator==(const SparsePolynomial& o) const {
    if (terms_.size() != o.terms_.size()) return false;
    for (std::size_t i = 0; i < terms_.size(); ++i)
        if (terms_[i].first != o.terms_[i].first || terms_[i].second != o.terms_[i].second) return false;
    return true;
}

namespace {
template <class F>
SparsePolynomial map_coefficients(const std::vector<SparsePolynomial::Term>& in, F f, std::vector<SparsePolynomial::Term>& out) {
    for (const auto& [k, c] : in) {
        cln::cl_N v = f(c);
        if (!cln::zerop(v)) out.emplace_back(k, v);
    }
    return {};
}
}  // namespace

SparsePolynomial SparsePolynomial::conj() const {
    SparsePolynomial r;
    map_coefficients(terms_, [](const cln::cl_N& c) { return cln::conjugate(c); }, r.terms_);
    return r;
}
SparsePolynomial SparsePolynomial::real_part() const {
    SparsePolynomial r;
    map_coefficients(terms_, [](const cln::cl_N& c) { return cln::cl_N(cln::realpart(c)); }, r.terms_);
    return r;
}
SparsePolynomial SparsePolynomial::imag_part() const {
    SparsePolynomial r;
    map_coefficients(terms_, [](const cln::cl_N& c) { return cln::cl_N(cln::imagpart(c)); }, r.terms_);
    return r;
}
SparsePolynomial SparsePolynomial::times(const cln::cl_N& s) const {
    SparsePolynomial r;
    if (cln::zerop(s)) return r;
    map_coefficients(terms_, [&](const cln::cl_N& c) { return c * s; }, r.terms_);
    return r;
}

SparsePolynomial operator-(const SparsePolynomial& a) {
    // -c, not c * cl_N(-1): CLN's inline constructor from a negative int
    // left-shifts a negative value (undefined behaviour, UBSan shift-base).
    SparsePolynomial r;
    map_coefficients(a.terms_, [](const cln::cl_N& c) { return cln::cl_N(-c); }, r.terms_);
    return r;
}

bool SparsePolynomial::divide(const SparsePolynomial& a, const SparsePolynomial& b, SparsePolynomial& q) {
    if (b.is_zero()) return false;
    q = SparsePolynomial();
    if (a.is_zero()) return true;
    static const Key guards = guard_mask();
    std::map<Key, cln::cl_N> r(a.terms_.begin(), a.terms_.end());
    const Term& lead = b.terms_.back();
    const cln::cl_N inv = 1 / lead.second;
    std::vector<Term> quotient;
    while (!r.empty()) {
        auto top = std::prev(r.end());
        // Field-wise top >= lead, i.e. no borrow into any guard bit.
        // Field-wise top >= lead: with every guard bit set in the minuend, a
        // field that would borrow clears its own guard bit instead.
        if ((((top->first | guards) - lead.first) & guards) != guards) return false;
        const Key diff = top->first - lead.first;
        const cln::cl_N c = top->second * inv;
        quotient.emplace_back(diff, c);
        for (const auto& [kb, cb] : b.terms_) {
            const Key k = diff + kb;
            auto it = r.find(k);
            if (it == r.end()) r.emplace(k, -c * cb);
            else {
                it->second = it->second - c * cb;
                if (cln::zerop(it->second)) r.erase(it);
            }
        }
    }
    std::sort(quotient.begin(), quotient.end(), [](const Term& x, const Term& y) { return x.first < y.first; });
    q.terms_ = std::move(quotient);
    return true;
}

SparsePolynomial operator+(const SparsePolynomial& a, const SparsePolynomial& b) {
    SparsePolynomial r;
    r.terms_.reserve(a.terms_.size() + b.terms_.size());
    std::size_t i = 0, j = 0;
    while (i < a.terms_.size() || j < b.terms_.size()) {
        if (j == b.terms_.size() || (i < a.terms_.size() && a.terms_[i].first < b.terms_[j].first)) {
            r.terms_.push_back(a.terms_[i++]);
        } else if (i == a.terms_.size() || b.terms_[j].first < a.terms_[i].first) {
            r.terms_.push_back(b.terms_[j++]);
        } else {
            cln::cl_N c = a.terms_[i].second + b.terms_[j].second;
            if (!cln::zerop(c)) r.terms_.emplace_back(a.terms_[i].first, c);
            ++i, ++j;
        }
    }
    return r;
}

SparsePolynomial operator*(const SparsePolynomial& a, const SparsePolynomial& b) {
    SparsePolynomial r;
    if (a.is_zero() || b.is_zero()) return r;
    if (a.terms_.size() == 1 && a.terms_[0].first == 0) return b.times(a.terms_[0].second);
    if (b.terms_.size() == 1 && b.terms_[0].first == 0) return a.times(b.terms_[0].second);
    std::unordered_map<Key, cln::cl_N, KeyHash> acc;
    acc.reserve(a.terms_.size() * 4 + b.terms_.size() * 4);
    for (const auto& [ka, ca] : a.terms_)
        for (const auto& [kb, cb] : b.terms_) {
            const Key k = add_keys(ka, kb);
            auto it = acc.find(k);
            if (it == acc.end()) acc.emplace(k, ca * cb);
            else it->second = it->second + ca * cb;
        }
    r.terms_.reserve(acc.size());
    for (auto& [k, c] : acc)
        if (!cln::zerop(c)) r.terms_.emplace_back(k, std::move(c));
    std::sort(r.terms_.begin(), r.terms_.end(), [](const SparsePolynomial::Term& x, const SparsePolynomial::Term& y) { return x.first < y.first; });
    return r;
}

}  // namespace bristlebot
