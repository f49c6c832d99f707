// Derives the bristle-bot through the installed library and prints the exact
// mean velocity mean(w_j) at a rational point, one "j exact value" line per
// order (the same strings as `bristlebot derive --json` prints).
#include <bristlebot/engine/derivation.h>
#include <bristlebot/model/model_library.h>

#include <iostream>

int main(int argc, char** argv) {
    using namespace bristlebot;
    const std::string at = argc > 1 ? argv[1] : "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3";
    try {
        const auto model = load_model(MODELS_DIR "/bristlebot.model");
        DerivationOptions options;
        options.order = 4;
        const Derivation d = derive(model, ParameterPoint::parse(at, *model), options);
        for (std::size_t j = 0; j < d.mean_velocity.size(); ++j)
            std::cout << j << ' ' << d.mean_velocity[j] << ' ' << d.value(d.mean_velocity[j]) << '\n';
    } catch (const Error& e) {
        std::cerr << "mean_velocity: " << e.what() << '\n';
        return 2;
    }
    return 0;
}
