#include "series/integer_basis.h"

namespace bristlebot {

IntegerBasis::~IntegerBasis() {
    for (auto& list : powers_)
        for (fmpz* p : list) {
            fmpz_clear(p);
            delete p;
        }
}

std::size_t IntegerBasis::index_of(const fmpz_t f) {
    for (std::size_t i = 0; i < powers_.size(); ++i)
        if (fmpz_equal(powers_[i][1], f)) return i;
    fmpz* one = new fmpz;
    fmpz_init_set_ui(one, 1);
    fmpz* first = new fmpz;
    fmpz_init_set(first, f);
    powers_.push_back({one, first});
    return powers_.size() - 1;
}

std::vector<unsigned> IntegerBasis::factorize(const fmpz_t q_in) {
    std::vector<unsigned> e;
    fmpz_t q, p;
    fmpz_init_set(q, q_in);
    fmpz_init(p);
    auto add = [&](const fmpz_t f) {
        const std::size_t i = index_of(f);
        if (e.size() <= i) e.resize(i + 1, 0);
        ++e[i];
    };
    for (std::size_t i = 0; i < powers_.size() && fmpz_cmp_ui(q, 1) > 0; ++i) {
        while (fmpz_divisible(q, powers_[i][1])) {
            if (e.size() <= i) e.resize(i + 1, 0);
            ++e[i];
            fmpz_divexact(q, q, powers_[i][1]);
        }
    }
    for (ulong prime = 2; prime < 200 && fmpz_cmp_ui(q, 1) > 0; ++prime) {
        while (fmpz_divisible_si(q, static_cast<slong>(prime))) {
            fmpz_set_ui(p, prime);
            add(p);
            fmpz_divexact_ui(q, q, prime);
        }
    }
    if (fmpz_cmp_ui(q, 1) > 0) add(q);
    fmpz_clear(q);
    fmpz_clear(p);
    while (!e.empty() && e.back() == 0) e.pop_back();
    return e;
}

const fmpz* IntegerBasis::power(std::size_t i, unsigned e) {
    auto& list = powers_[i];
    while (list.size() <= e) {
        fmpz* next = new fmpz;
        fmpz_init(next);
        fmpz_mul(next, list.back(), list[1]);
        list.push_back(next);
    }
    return list[e];
}

void IntegerBasis::cancel(fmpz_t common, std::vector<unsigned>& e, fmpz_t removed) {
    fmpz_one(removed);
    for (std::size_t i = 0; i < e.size(); ++i)
        while (e[i] > 0 && fmpz_divisible(common, power(i, 1))) {
            fmpz_divexact(common, common, power(i, 1));
            fmpz_mul(removed, removed, power(i, 1));
            --e[i];
        }
}

void IntegerBasis::value(fmpz_t out, const std::vector<unsigned>& e) {
    fmpz_one(out);
    for (std::size_t i = 0; i < e.size(); ++i)
        if (e[i]) fmpz_mul(out, out, power(i, e[i]));
}

}  // namespace bristlebot
