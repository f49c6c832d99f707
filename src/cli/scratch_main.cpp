#include "engine/derivation.h"
#include "emit/json_writer.h"
#include "check/residual_check.h"
#include <iostream>
using namespace bristlebot;
int main(int argc, char** argv) {
    auto model = std::make_shared<const Model>(Model::from_file(BRISTLEBOT_DERIVATIONS_DIR "/bristlebot.model"));
    DerivationOptions o; o.order = std::atoi(argv[1]); o.reversal = getenv("NOREV") == nullptr;
    ParameterPoint pt = ParameterPoint::parse(argc > 2 ? argv[2] : "", *model);
    Derivation d = derive(model, pt, o);
    std::cout << to_json(d).dump(1) << std::endl;
    std::cerr << "time " << d.seconds << std::endl;
    if (getenv("NOCHECK")) return 0;
    auto r = check_residual(d);
    std::cerr << "residual ok=" << r.ok << " " << r.failure << " checked " << r.checked_orders << std::endl;
}
