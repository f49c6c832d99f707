// An application: what one study (a paper and its models) adds to the
// generic outputs of the engine for the models that declare it with the
// model-file statement `errata NAME`: its errata (the LaTeX document's
// errata section) and its names for derived quantities (the LaTeX document
// and the `derive` summary). The engine, the emitters and the command line
// name everything after the model; only an application knows a paper.
#pragma once

#include "emit/latex_document.h"
#include "model/model.h"

#include <map>
#include <string>
#include <vector>

namespace bristlebot::app {

// Plain-text names for the `derive` summary.
struct TextNotation {
    // Order j -> what the mean-velocity coefficient of order j is called.
    std::map<int, std::string> mean_velocity_names;
    // Label of the first-harmonic forcing phase.
    std::string phase = "phase";
};

struct Notation {
    LatexNotation latex;
    TextNotation text;
};

struct Application {
    std::string name;  // as in `errata NAME`
    std::vector<Erratum> errata;
    // The notation applies to the declaring models whose small parameter
    // has this name (a paper's names belong to its own expansion).
    std::map<std::string, Notation> notation_by_small;
};

// What the model's declared applications contribute (generic notation and
// no errata section for a model that declares none). Throws ModelError,
// naming the model, for an errata name no application provides.
struct ModelAnnotations {
    LatexAnnotations latex;
    TextNotation text;
};
ModelAnnotations annotations(const Model& model);

// Names of all applications, for messages and docs.
std::vector<std::string> application_names();

}  // namespace bristlebot::app
