#include "app/application.h"

#include "app/bristlebot/paper_notation.h"
#include "base/errors.h"

namespace bristlebot::app {

namespace {

const std::vector<Application>& registry() {
    static const std::vector<Application> all = {cicconofri_desimone()};
    return all;
}

}  // namespace

std::vector<std::string> application_names() {
    std::vector<std::string> names;
    for (const Application& a : registry()) names.push_back(a.name);
    return names;
}

ModelAnnotations annotations(const Model& model) {
    ModelAnnotations out;
    for (const std::string& name : model.errata()) {
        const Application* found = nullptr;
        for (const Application& a : registry())
            if (a.name == name) found = &a;
        if (!found) {
            std::string known;
            for (const std::string& n : application_names()) known += (known.empty() ? "" : ", ") + n;
            throw ModelError("model '" + model.name() + "' declares errata '" + name +
                             "', which no application provides (known: " + known + ")");
        }
        out.latex.errata_section = true;
        out.latex.errata.insert(out.latex.errata.end(), found->errata.begin(), found->errata.end());
        auto n = found->notation_by_small.find(model.small().get_name());
        if (n != found->notation_by_small.end()) {
            out.latex.notation = n->second.latex;
            out.text = n->second.text;
        }
    }
    return out;
}

}  // namespace bristlebot::app
