#include "resum/radius_report.h"

#include "emit/json_writer.h"
#include "resum/pade.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace bristlebot::resum {

namespace {

constexpr long double kPi = 3.14159265358979323846264338327950288L;

SeriesRadius analyse(const std::string& name, const CoefficientSequence& majorant,
                     const std::vector<CoefficientSequence>& samples) {
    SeriesRadius s;
    s.name = name;
    s.sequence = majorant.name;
    s.stride = majorant.stride;
    s.root = root_test(majorant);
    s.ratio = domb_sykes(majorant);
    s.pade = pade_pole(samples);
    return s;
}

// Every approximant [N-M/M], M >= 1, singular: the Toeplitz systems have no
// full rank at all, e.g. the series terminates.
void require_some_pade(const CoefficientSequence& s) {
    const int N = static_cast<int>(s.b.size()) - 1;
    std::string last;
    for (int M = N / 2; M >= 1; --M) {
        try {
            pade(s.b, N - M, M);
            return;
        } catch (const PadeError& e) {
            last = e.what();
        }
    }
    throw PadeError("every Pade approximant of " + s.name + " is singular (" + last + ")");
}

std::string fmt(double v, const char* f = "%.5f") {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string cell(const RadiusEstimate& e) {
    if (!e.ok) return "-";
    return fmt(e.radius) + " +- " + fmt(e.error, "%.1e");
}

nlohmann::ordered_json estimate_json(const RadiusEstimate& e) {
    nlohmann::ordered_json j;
    j["method"] = e.method;
    j["ok"] = e.ok;
    if (e.ok) {
        j["radius"] = e.radius;
        j["error"] = e.error;
    }
    j["history"] = nlohmann::ordered_json::array();
    for (const auto& [K, R] : e.history) j["history"].push_back({{"order", K}, {"radius", R}});
    if (!e.note.empty()) j["note"] = e.note;
    return j;
}

}  // namespace

const RadiusEstimate& SeriesRadius::best() const {
    const RadiusEstimate* b = &pade;
    for (const RadiusEstimate* e : {&pade, &ratio, &root})
        if (e->ok && (!b->ok || e->error < b->error)) b = e;
    return *b;
}

RadiusReport analyse_radius(const Derivation& d) {
    if (!d.point.all_numeric())
        throw UsageError("radius needs a numeric value for every parameter (--at); none for " + d.point.missing(*d.model));
    const Model& m = *d.model;
    RadiusReport r;
    r.model = m.name();
    r.ring = d.ring;
    r.order = d.order;
    // In the model's declaration order, as derive's summary prints them.
    for (const auto& p : m.parameters())
        r.parameters.emplace_back(p.name, exact_string(GiNaC::ex(p.symbol).subs(d.point.substitutions())));
    for (const auto& a : m.angles())
        r.parameters.emplace_back(a.tan_symbol.get_name(),
                                  exact_string(GiNaC::ex(a.tan_symbol).subs(d.point.substitutions())));
    r.small = m.small().get_name();
    if (m.velocity()) {
        const CoefficientSequence mean = mean_sequence(d);
        if (static_cast<int>(mean.b.size()) < kMinCoefficients)
            throw UsageError("--order " + std::to_string(d.order) +
                             " is too small for the radius estimators (the mean series needs " +
                             std::to_string(kMinCoefficients) +
                             " coefficients: order >= " + std::to_string((kMinCoefficients - 1) * mean.stride) + ")");
        require_some_pade(mean);
        r.series.push_back(analyse(mean.name, mean, {mean}));
    } else if (d.order + 1 < kMinCoefficients) {
        throw UsageError("--order must be at least " + std::to_string(kMinCoefficients - 1) +
                         " for the radius estimators");
    }
    // A resonant model's unknown constants (omega(eps) of van der Pol, a(q) of
    // Mathieu): their own coefficient sequences.
    for (const auto& c : m.constants()) {
        const CoefficientSequence s = constant_sequence(d, c.name);
        r.series.push_back(analyse(c.name, s, {s}));
    }
    for (const auto& f : m.functions()) {
        if (!f.unknown) continue;
        std::vector<CoefficientSequence> samples;
        for (int i = 0; i < kTauSamples; ++i) samples.push_back(point_sequence(d, f.name, 2 * kPi * i / kTauSamples));
        r.series.push_back(analyse(f.name, harmonic_max_sequence(d, f.name), samples));
    }
    for (const auto& f : m.functions()) {
        if (f.unknown || !d.series.count(f.name) || d.series.at(f.name).size() < 2) continue;
        // Leading order n_0 + eta n_1(tau), n_0 constant: positive for eta < n_0 / max|n_1|.
        long double n0 = 0, amp = 0;
        for (const Harmonic& h : d.series.at(f.name)[0])
            if (h.k == 0) n0 = to_long_double(h.cos);
        for (const Harmonic& h : d.series.at(f.name)[1])
            amp += std::hypot(to_long_double(h.cos), to_long_double(h.sin));
        if (amp > 0 && n0 > 0) r.bounds.push_back({f.name, static_cast<double>(n0 / amp)});
    }
    return r;
}

std::string format_table(const RadiusReport& r) {
    std::ostringstream out;
    out << "model      " << r.model << "\norder      " << r.order << " in " << r.small << " (coefficient ring: " << r.ring
        << ")\nparameters ";
    for (std::size_t i = 0; i < r.parameters.size(); ++i)
        out << (i ? ", " : "") << r.parameters[i].first << " = " << r.parameters[i].second;
    out << "\nradius of convergence in " << r.small << " (estimate +- settling over the last orders):\n";
    char line[256];
    std::snprintf(line, sizeof line, "  %-10s %-24s %-24s %-24s %s\n", "series", "root test", "Domb-Sykes", "Pade pole",
                  "best");
    out << line;
    for (const SeriesRadius& s : r.series) {
        std::snprintf(line, sizeof line, "  %-10s %-24s %-24s %-24s %s\n", s.name.c_str(), cell(s.root).c_str(),
                      cell(s.ratio).c_str(), cell(s.pade).c_str(), s.best().ok ? fmt(s.best().radius).c_str() : "-");
        out << line;
    }
    for (const SeriesRadius& s : r.series) {
        out << "  " << s.name << ": root test and Domb-Sykes on " << s.sequence
            << (s.stride == 2 ? " (series in eta^2)" : "");
        if (!s.ratio.note.empty()) out << "; Domb-Sykes: " << s.ratio.note;
        if (!s.pade.note.empty()) out << "; Pade: " << s.pade.note;
        out << "\n";
    }
    for (const PhysicalBound& b : r.bounds) {
        out << "physical   " << b.function << " > 0 at leading order for eta < " << fmt(b.eta, "%.6g");
        for (const SeriesRadius& s : r.series)
            if (s.best().ok)
                out << "; " << s.name << (s.best().radius < b.eta ? " converges only inside" : " converges beyond");
        out << "\n";
    }
    return out.str();
}

nlohmann::ordered_json to_json(const RadiusReport& r) {
    nlohmann::ordered_json j;
    j["model"] = r.model;
    j["order"] = r.order;
    j["ring"] = r.ring;
    j["parameters"] = nlohmann::ordered_json::object();
    for (const auto& [name, value] : r.parameters) j["parameters"][name] = value;
    j["series"] = nlohmann::ordered_json::array();
    for (const SeriesRadius& s : r.series) {
        nlohmann::ordered_json e;
        e["name"] = s.name;
        e["sequence"] = s.sequence;
        e["variable"] = s.stride == 2 ? "eta^2" : "eta";
        e["root_test"] = estimate_json(s.root);
        e["domb_sykes"] = estimate_json(s.ratio);
        e["pade"] = estimate_json(s.pade);
        if (s.best().ok) {
            e["radius"] = s.best().radius;
            e["error"] = s.best().error;
            e["method"] = s.best().method;
        }
        j["series"].push_back(e);
    }
    j["physical_bounds"] = nlohmann::ordered_json::array();
    for (const PhysicalBound& b : r.bounds) j["physical_bounds"].push_back({{"function", b.function}, {"eta", b.eta}});
    return j;
}

}  // namespace bristlebot::resum
