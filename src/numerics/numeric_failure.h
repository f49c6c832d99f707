// NumericFailure (src/base/errors.h) is the one exception type raised by the
// numerics layer when an integration or a periodic-orbit solve cannot produce
// a trustworthy answer (step-size underflow, non-finite state, loss of ground
// contact, exhausted step/iteration/wall-time budget). The message names the
// cause and the parameters of the system, so a failing sweep point can be
// reproduced.
#pragma once

#include "base/errors.h"
