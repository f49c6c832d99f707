// The kinds of failure a bristlebot command can meet. Every exception the
// project throws is one of these; the command line maps them to exit codes
// in one place (src/cli/main.cpp): a failed verification is 1, every error
// below is one line on stderr with exit status 2, except InternalError (a
// broken invariant of the engine: a bug, status 3). Messages are written
// in the user's terms (option, file, line, model names), never internal
// symbol or function names.
#pragma once

#include <stdexcept>
#include <string>

namespace bristlebot {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad input on the command line or in a data file the user named: an option,
// a parameter point, a robot file, an output path.
class UsageError : public Error {
public:
    using Error::Error;
};

// A model file that is malformed, or a model the engine cannot solve
// (resonant or singular operator, undetermined mean, unreachable tuning).
class ModelError : public Error {
public:
    using Error::Error;
};

// An integration, a periodic-orbit solve or a floating evaluation that cannot
// give a trustworthy answer (step-size underflow, non-finite state, loss of
// ground contact, exhausted budget, non-finite intermediate value).
class NumericFailure : public Error {
public:
    using Error::Error;
};

// A broken invariant of the engine itself (a bug, not the user's input).
class InternalError : public Error {
public:
    using Error::Error;
};

}  // namespace bristlebot
