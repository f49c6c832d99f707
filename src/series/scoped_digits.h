// ScopedDigits: GiNaC's global decimal precision (Digits) set for one scope.
// Exact expressions are turned into doubles by evalf at 40 digits: evalf
// adds terms in GiNaC's storage order, which follows hash values (ASLR), so
// at the default 17 digits the last bits of a double could differ between
// runs; from 40 digits the rounding to double is the same every time.
#pragma once

#include <ginac/ginac.h>

namespace bristlebot {

class ScopedDigits {
public:
    explicit ScopedDigits(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
    ~ScopedDigits() { GiNaC::Digits = saved_; }
    ScopedDigits(const ScopedDigits&) = delete;
    ScopedDigits& operator=(const ScopedDigits&) = delete;

    static constexpr long for_double = 40;

private:
    long saved_;
};

}  // namespace bristlebot
