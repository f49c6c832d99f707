// A user's program on the exported C++ (README, "Using the exported code").
// Generate the code, then compile it together with this file; it needs only
// the standard library:
//   bristlebot export --model bristlebot --order 4 --cpp gen/
//   c++ -std=c++17 -O2 -I gen robot_speed.cpp gen/bristlebot_order4.cpp -o robot_speed
// Prints the paper's w* (the eta^2 mean-velocity coefficient) and the mean
// velocity sum_{j<=4} eta^j <w_j> at xi=2, lambda=1/2, omega=2, c=1/3,
// tan_alpha=3/4 for a few eta.
#include "bristlebot_order4.h"

#include <cstdio>
#include <initializer_list>

int main() {
    namespace bot = bristlebot::generated::bristlebot_order4;
    bot::Parameters p;
    p.xi = 2, p.lambda = 0.5, p.omega = 2, p.c = 1.0 / 3, p.tan_alpha = 0.75;
    std::printf("w* = %.17g\n", bot::mean_velocity_2(p));
    for (double eta : {0.05, 0.1, 0.2}) std::printf("eta = %.2f  mean velocity = %.17g\n", eta, bot::mean_velocity_sum(p, eta));
    return 0;
}
