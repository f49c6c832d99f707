// IrrationalConstant: a constant of the model that the exact coefficient
// rings cannot hold: not a rational function of the free parameters with
// (Gaussian) rational coefficients, because of a fractional power such as
// sqrt(2) (sqrt(a) at a = 2) or sqrt(a) with a symbolic. Raised by the
// symbolic ring, the last resort of an exact derivation (derive() adds the
// model's name and the way out, the floating rings of derive --numeric).
// A polynomial in an opaque symbol s = sqrt(2) would not know s^2 = 2, so
// a vanishing determinant could pass for a regular one: the exact rings
// refuse instead of guessing.
#pragma once

#include "base/errors.h"

namespace bristlebot {

class IrrationalConstant : public ModelError {
public:
    using ModelError::ModelError;
};

}  // namespace bristlebot
