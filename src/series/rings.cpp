#include "series/rings.h"

#include "base/errors.h"
#include "series/scoped_digits.h"

#include <algorithm>

#include <sstream>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {
// The value of a constant expression at the point, evaluated with `digits`
// decimal digits when it is not exact (see scoped_digits.h).
numeric numeric_value(const ex& e, const exmap& values, bool exact, long digits = ScopedDigits::for_double) {
    const ScopedDigits precision(digits);
    // A denominator that vanishes at the point is reported before the
    // substitution: GiNaC's power::eval throws "division by zero" from inside
    // subs() and leaks the half-built expression (LeakSanitizer).
    const ex den = numer_denom(e).op(1).subs(values);
    if (den.is_zero()) throw ModelError("a constant of the model has a vanishing denominator at this parameter point");
    ex v = e.subs(values);
    if (exact) v = normal(v);
    if (!exact || !is_a<numeric>(v)) v = v.evalf();
    if (!is_a<numeric>(v))
        throw std::runtime_error("a constant of the model does not evaluate to a number: " +
                                 [&] { std::ostringstream s; s << v; return s.str(); }());
    return ex_to<numeric>(v);
}
}  // namespace

ExactRing::Elem ExactRing::constant(const ex& e) const {
    const numeric v = numeric_value(e, values_, true);
    if (!v.real().is_rational() || !v.imag().is_rational())
        throw std::runtime_error("exact derivation needs rational parameter values");
    return Elem::from_number(v.to_cl_N(), *basis_);
}

FloatRing::Elem FloatRing::constant(const ex& e) const {
    const numeric v =
        numeric_value(e, values_, false, std::max<long>(static_cast<long>(digits_) + 10, ScopedDigits::for_double));
    const cln::float_format_t ff = cln::float_format(digits_);
    const cln::cl_N z = v.to_cl_N();
    return cln::complex(cln::cl_float(cln::realpart(z), ff), cln::cl_float(cln::imagpart(z), ff));
}

ComplexDoubleRing::Elem ComplexDoubleRing::constant(const ex& e) const {
    const numeric v = numeric_value(e, values_, false);
    return Elem(v.real().to_double(), v.imag().to_double());
}

}  // namespace bristlebot
