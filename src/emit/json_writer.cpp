#include "emit/json_writer.h"

#include "model/canonical_print.h"

#include <sstream>
#include <vector>

namespace bristlebot {

using namespace GiNaC;
using json = nlohmann::ordered_json;

// The JSON and then the summary print the same derived quantities (the
// summary only to count their characters): a long text is kept for its
// expression object (held here, so its address is not reused), the last
// few dozen of them. GiNaC expressions are immutable, so the text stays
// right.
std::string exact_string(const ex& e) {
    struct Entry {
        ex expression;
        std::string text;
    };
    thread_local std::vector<Entry> recent;
    constexpr std::size_t kept = 64, long_text = 200;
    if (is_a<numeric>(e) || is_a<symbol>(e)) return canonical_string(e);
    const basic* object = &ex_to<basic>(e);
    for (const Entry& r : recent)
        if (&ex_to<basic>(r.expression) == object) return r.text;
    std::string text = canonical_string(e);
    if (text.size() > long_text) {
        if (recent.size() == kept) recent.erase(recent.begin());
        recent.push_back({e, text});
    }
    return text;
}

namespace {
// factor() returns its irreducible factors in whatever collected form its
// algorithm produced (e.g. (16*t^4+24*t^2+9)*lambda^2+... against the same
// polynomial expanded): each is expanded, so equal factors print equally.
ex with_expanded_factors(const ex& f) {
    if (is_a<mul>(f)) {
        ex product = 1;
        for (const ex& x : f) product *= with_expanded_factors(x);
        return product;
    }
    if (is_a<power>(f)) return pow(expand(f.op(0)), f.op(1));
    return expand(f);
}
}  // namespace

ex canonical_quotient(const ex& e) {
    if (!e.info(info_flags::rational_function)) return e;
    const ex nd = numer_denom(normal(e));
    const ex den = expand(nd.op(1));
    if (is_a<numeric>(den)) return expand(nd.op(0)) / den;
    return expand(nd.op(0)) / with_expanded_factors(factor(den));
}

namespace {

json series_json(const Derivation& d, const std::vector<HarmonicList>& orders) {
    json list = json::array();
    for (const HarmonicList& hl : orders) {
        json entry = json::array();
        for (const Harmonic& h : hl) {
            json jh;
            jh["k"] = h.k;
            jh["cos"] = exact_string(h.cos);
            jh["sin"] = exact_string(h.sin);
            if (d.point.all_numeric()) {
                jh["cos_value"] = d.value(h.cos);
                jh["sin_value"] = d.value(h.sin);
            }
            entry.push_back(jh);
        }
        list.push_back(entry);
    }
    return list;
}

// The same, from the texts the symbolic ring wrote itself (no values: a
// symbolic series has none).
json series_text_json(const std::vector<std::vector<HarmonicText>>& orders) {
    json list = json::array();
    for (const auto& hl : orders) {
        json entry = json::array();
        for (const HarmonicText& h : hl) {
            json jh;
            jh["k"] = h.k;
            jh["cos"] = h.cos;
            jh["sin"] = h.sin;
            entry.push_back(jh);
        }
        list.push_back(entry);
    }
    return list;
}

json exact_list(const Derivation& d, const std::vector<ex>& values, bool with_value) {
    json list = json::array();
    for (const ex& v : values) {
        json e;
        e["exact"] = exact_string(v);
        if (with_value) e["value"] = d.value(v);
        list.push_back(e);
    }
    return list;
}

}  // namespace

json to_json(const Derivation& d) {
    const bool numeric_point = d.point.all_numeric();
    json j;
    j["model"] = d.model->name();
    j["order"] = d.order;
    // Every series below is indexed by the power of this parameter (eta on
    // the tuned route, r0 on the forced route).
    j["small_parameter"] = d.model->small().get_name();
    json params = json::object();
    for (const auto& p : d.model->parameters()) {
        json e;
        const ex v = ex(p.symbol).subs(d.point.substitutions());
        e["exact"] = exact_string(v);
        const ex nv = v.subs(d.point.numeric_substitutions()).evalf();
        if (is_a<numeric>(nv)) e["value"] = ex_to<numeric>(nv).to_double();
        for (const auto& entry : d.point.entries())
            if (entry.name == p.name) e["origin"] = entry.origin;
        params[p.name] = e;
    }
    for (const auto& a : d.model->angles()) {
        for (const auto& entry : d.point.entries())
            if (entry.name == a.name)
                params[a.name] = json{{"exact", exact_string(entry.value)},
                                      {"value", ex_to<numeric>(entry.value.evalf()).to_double()},
                                      {"origin", entry.origin}};
        json e;
        const ex v = ex(a.tan_symbol).subs(d.point.substitutions());
        e["exact"] = exact_string(v);
        const ex nv = ex(a.tan_symbol).subs(d.point.numeric_substitutions()).evalf();
        if (is_a<numeric>(nv)) e["value"] = ex_to<numeric>(nv).to_double();
        params[a.tan_symbol.get_name()] = e;
    }
    j["parameters"] = params;
    j["ring"] = d.ring;
    json series = json::object();
    const SeriesTable::TextMap* texts = d.point.all_numeric() ? nullptr : d.series.texts();
    for (const auto& name : d.series_names)
        series[name] = texts ? series_text_json(texts->at(name)) : series_json(d, d.series.at(name));
    j["series"] = series;
    j["mean_velocity"] = exact_list(d, d.mean_velocity, numeric_point);
    // A resonant model's unknown constants (omitted without them, so that
    // other models' documents are unchanged).
    if (!d.model->constants().empty()) {
        json constants = json::object();
        for (const auto& c : d.model->constants()) constants[c.name] = exact_list(d, d.constants.at(c.name), numeric_point);
        j["constants"] = constants;
    }
    std::vector<ex> omega_inv;
    for (const ex& x : d.omega_inv) omega_inv.push_back(canonical_quotient(x));
    j["omega_inv"] = exact_list(d, omega_inv, numeric_point);
    if (!d.omega_inv_omitted.empty()) j["omega_inv_note"] = d.omega_inv_omitted;
    // A model with a forcing output (the tuned route) also gives the force
    // amplitude r0 as a series in its small parameter and the reversion;
    // on the forced route r0 is the small parameter itself.
    if (!d.model->forcing()) return j;
    j["forcing_amplitude"] = exact_list(d, d.forcing_amplitude, numeric_point);
    j["eta_of_r0"] = exact_list(d, d.eta_of_r0, numeric_point);
    json first;
    first["rho_omega"] = exact_string(d.rho);
    first["phi_omega"] = exact_string(d.phi);
    if (numeric_point && !d.rho.is_zero()) {
        first["rho_omega_value"] = d.value(d.rho);
        first["phi_omega_value"] = d.value(d.phi);
    }
    j["first_order_forcing"] = first;
    return j;
}

}  // namespace bristlebot
