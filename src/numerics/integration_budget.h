// IntegrationOptions and IntegrationBudget: the tolerances and the work
// limits of the checked integration (integrate.h), apart from it so that the
// headers declaring the solvers' options and results (periodic_orbit.h,
// resonant_orbit.h and those above them) do not pull in Boost.Odeint.
#pragma once

#include <chrono>
#include <cstddef>
#include <sstream>
#include <string>

namespace bristlebot {

struct IntegrationOptions {
    double abs_tol = 1e-13;
    double rel_tol = 1e-13;
    double initial_step_fraction = 1e-2;  // first trial step, as a fraction of the period
    double min_step_fraction = 1e-12;     // smaller steps = underflow, as a fraction of the period
    std::size_t max_steps = 5'000'000;    // total step attempts in one budget
    double max_wall_seconds = 10.0;       // per budget
};

// Work budget shared by all integrations of one solve (one periodic orbit).
class IntegrationBudget {
public:
    explicit IntegrationBudget(const IntegrationOptions& o) : opt_(o), start_(std::chrono::steady_clock::now()) {}

    const IntegrationOptions& options() const { return opt_; }
    std::size_t attempts() const { return attempts_; }
    std::size_t accepted() const { return accepted_; }
    double elapsed_seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

    // Returns an empty string while within budget, else the reason.
    std::string charge(bool accepted) {
        ++attempts_;
        if (accepted) ++accepted_;
        if (attempts_ > opt_.max_steps) return "step budget exceeded (" + std::to_string(opt_.max_steps) + " steps)";
        if ((attempts_ & 255u) == 0 && elapsed_seconds() > opt_.max_wall_seconds) {
            std::ostringstream os;
            os << "wall-time budget exceeded (" << opt_.max_wall_seconds << " s)";
            return os.str();
        }
        return {};
    }

private:
    IntegrationOptions opt_;
    std::chrono::steady_clock::time_point start_;
    std::size_t attempts_ = 0, accepted_ = 0;
};

}  // namespace bristlebot
