#include "model/model.h"

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace bristlebot {

using namespace GiNaC;

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

// Joins continuation lines and strips comments; keeps line numbers for errors.
std::vector<std::pair<int, std::string>> statements(const std::string& text) {
    std::vector<std::pair<int, std::string>> out;
    std::istringstream in(text);
    std::string line, pending;
    int number = 0, start = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line = line.substr(0, hash);
        line = trim(line);
        if (pending.empty()) start = number;
        if (!line.empty() && line.back() == '\\') {
            pending += line.substr(0, line.size() - 1) + " ";
            continue;
        }
        pending += line;
        if (!trim(pending).empty()) out.emplace_back(start, trim(pending));
        pending.clear();
    }
    if (!trim(pending).empty()) out.emplace_back(start, trim(pending));
    return out;
}

}  // namespace

class ModelReader {
public:
    explicit ModelReader(Model& m) : m_(m) {}

    void statement(const std::string& s) {
        std::smatch g;
        static const std::regex model_re(R"(model\s+(\w+)\s*(?:\"([^\"]*)\")?)");
        static const std::regex small_re(R"(small\s+(\w+))");
        static const std::regex param_re(R"(parameter\s+(\w+)\s+(>\s*0|real))");
        static const std::regex angle_re(
            R"(angle\s+(\w+)\s+in\s+\(0,\s*pi/2\)\s*:\s*sin\s+(\w+)\s*,\s*cos\s+(\w+)\s*,\s*tan\s+(\w+))");
        static const std::regex let_re(R"(let\s+(\w+)\s*=\s*(.+))");
        static const std::regex unknown_re(R"(unknown\s+(\w+)\s*=\s*(.+))");
        static const std::regex ansatz_re(R"(ansatz\s+(\w+)\s*=\s*(.+))");
        static const std::regex equation_re(R"(equation\s+(.+))");
        static const std::regex output_re(R"(output\s+(\w+)\s*=\s*(.+))");
        static const std::regex tune_re(
            R"(tune\s+(\w+)\s+harmonics\s*>=\s*(\d+)\s+so\s+that\s+(\w+)\s+harmonics\s*>=\s*(\d+)\s+vanish)");
        static const std::regex velocity_re(R"(velocity\s+(\w+))");
        static const std::regex forcing_re(R"(forcing\s+(\w+)\s+scale\s+(.+))");
        static const std::regex errata_re(R"(errata\s+(\w+))");
        static const std::regex reversal_re(R"(reversal\s+(\w+)\s+at\s+(\S+)\s+with\s+(\w+)\s*=\s*(.+))");

        if (std::regex_match(s, g, model_re)) {
            m_.name = g[1];
            m_.title = g[2];
        } else if (std::regex_match(s, g, small_re)) {
            m_.small = realsymbol(g[1]);
            define(g[1], m_.small);
        } else if (std::regex_match(s, g, param_re)) {
            Parameter p{g[1], realsymbol(g[1]), g[2].str() != "real"};
            define(p.name, p.symbol);
            m_.parameters.push_back(p);
        } else if (std::regex_match(s, g, angle_re)) {
            AngleParameter a{g[1], realsymbol(g[1]), realsymbol(g[2]), realsymbol(g[3]), realsymbol(g[4])};
            define(a.name, a.symbol);
            define(g[2], a.sin_symbol);
            define(g[3], a.cos_symbol);
            define(g[4], a.tan_symbol);
            m_.angles.push_back(a);
        } else if (std::regex_match(s, g, let_re)) {
            define(g[1], parse(g[2]));
        } else if (std::regex_match(s, g, unknown_re)) {
            FunctionDecl f{g[1], true, parse(g[2]), 0};
            declare_function(f);
        } else if (std::regex_match(s, g, ansatz_re)) {
            FunctionDecl f{g[1], false, 0, parse(g[2])};
            declare_function(f);
        } else if (std::regex_match(s, g, equation_re)) {
            m_.equations.push_back(parse(g[1]));
        } else if (std::regex_match(s, g, output_re)) {
            m_.outputs.push_back(Output{g[1], parse(g[2])});
        } else if (std::regex_match(s, g, tune_re)) {
            if (g[2] != g[4]) throw std::runtime_error("tune: both harmonic bounds must agree");
            Tuning t{g[1], g[3], std::stoi(g[2])};
            const FunctionDecl* f = m_.function(t.function);
            if (!f || f->unknown) throw std::runtime_error("tune: '" + t.function + "' is not an ansatz");
            if (!m_.output(t.output)) throw std::runtime_error("tune: '" + t.output + "' is not an output");
            if (t.min_harmonic < 1) throw std::runtime_error("tune: harmonic bound must be >= 1");
            m_.tunings.push_back(t);
        } else if (std::regex_match(s, g, velocity_re)) {
            if (!m_.function(g[1])) throw std::runtime_error("velocity: unknown function " + g[1].str());
            m_.velocity = g[1];
        } else if (std::regex_match(s, g, forcing_re)) {
            if (!m_.output(g[1]) && !m_.function(g[1]))
                throw std::runtime_error("forcing: unknown output " + g[1].str());
            m_.forcing = g[1];
            m_.forcing_scale = parse(g[2]);
        } else if (std::regex_match(s, g, errata_re)) {
            m_.errata_.push_back(g[1]);
        } else if (std::regex_match(s, g, reversal_re)) {
            m_.reversal = Reversal{g[1], parse(g[2]), g[3], parse(g[4]), g[4]};
        } else {
            throw std::runtime_error("cannot read statement: " + s);
        }
    }

private:
    void define(const std::string& name, const ex& value) {
        if (m_.table_.count(name)) throw std::runtime_error("name defined twice: " + name);
        m_.table_[name] = value;
    }
    void declare_function(const FunctionDecl& f) {
        define(f.name, m_.derivative_symbol(f.name, 0));
        m_.functions.push_back(f);
    }
    ex parse(const std::string& text) {
        // f'' and f' become the derivative symbols f__d2, f__d1.
        static const std::regex prime_re(R"((\w+)('+))");
        std::string out;
        auto begin = std::sregex_iterator(text.begin(), text.end(), prime_re);
        std::size_t last = 0;
        for (auto it = begin; it != std::sregex_iterator(); ++it) {
            const std::smatch& g = *it;
            const std::string fn = g[1];
            const int m = static_cast<int>(g[2].length());
            if (!m_.function(fn)) throw std::runtime_error("derivative of a non-function: " + fn);
            const std::string sym = fn + "__d" + std::to_string(m);
            m_.table_.emplace(sym, m_.derivative_symbol(fn, m));
            out += text.substr(last, g.position(0) - last) + sym;
            last = g.position(0) + g.length(0);
        }
        out += text.substr(last);
        symtab table(m_.table_.begin(), m_.table_.end());
        table["tau"] = m_.tau;
        parser reader(table, true);  // strict: unknown names are errors
        try {
            return reader(out);
        } catch (const std::exception& e) {
            throw std::runtime_error("cannot parse '" + text + "': " + e.what());
        }
    }
    Model& m_;
};

Model Model::from_text(const std::string& text, const std::string& source_name) {
    Model m;
    ModelReader reader(m);
    for (const auto& [line, s] : statements(text)) {
        try {
            reader.statement(s);
        } catch (const std::exception& e) {
            throw std::runtime_error(source_name + ":" + std::to_string(line) + ": " + e.what());
        }
    }
    if (m.name.empty()) throw std::runtime_error(source_name + ": missing 'model' statement");
    if (m.equations.empty()) throw std::runtime_error(source_name + ": no equations");
    return m;
}

Model Model::from_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read model file " + path);
    std::stringstream buf;
    buf << in.rdbuf();
    return from_text(buf.str(), path);
}

const realsymbol& Model::derivative_symbol(const std::string& name, int m) const {
    auto key = std::make_pair(name, m);
    auto it = derivatives_.find(key);
    if (it != derivatives_.end()) return it->second;
    auto& self = const_cast<Model&>(*this);  // symbols are created lazily, once
    const std::string printed = m == 0 ? name : name + std::string(static_cast<std::size_t>(m), '\'');
    return self.derivatives_.emplace(key, realsymbol(m == 0 ? name : name + "__d" + std::to_string(m), printed))
        .first->second;
}

int Model::max_derivative(const std::string& name) const {
    int m = 0;
    for (const auto& [key, sym] : derivatives_)
        if (key.first == name) m = std::max(m, key.second);
    return m;
}

const FunctionDecl* Model::function(const std::string& name) const {
    for (const auto& f : functions)
        if (f.name == name) return &f;
    return nullptr;
}

int Model::function_index(const std::string& name) const {
    for (std::size_t i = 0; i < functions.size(); ++i)
        if (functions[i].name == name) return static_cast<int>(i);
    return -1;
}

const Output* Model::output(const std::string& name) const {
    for (const auto& o : outputs)
        if (o.name == name) return &o;
    return nullptr;
}

const realsymbol* Model::parameter_symbol(const std::string& name) const {
    for (const auto& p : parameters)
        if (p.name == name) return &p.symbol;
    for (const auto& a : angles)
        if (a.tan_symbol.get_name() == name) return &a.tan_symbol;
    return nullptr;
}

ex Model::angles_to_tangent(const ex& e) const {
    ex r = e;
    for (const auto& a : angles) {
        const ex s = a.sin_symbol, c = a.cos_symbol, t = a.tan_symbol;
        // sin/cos(angle + x) by the addition theorems.
        exmap rules;
        rules[sin(a.symbol + wild(0))] = s * cos(wild(0)) + c * sin(wild(0));
        rules[cos(a.symbol + wild(0))] = c * cos(wild(0)) - s * sin(wild(0));
        rules[sin(a.symbol)] = s;
        rules[cos(a.symbol)] = c;
        r = r.subs(rules, subs_options::algebraic);
        r = r.subs(s == t * c);
        if (!normal(r - r.subs(c == 1)).is_zero())
            throw std::runtime_error("the model depends on angle " + a.name + " other than through its tangent");
        r = r.subs(c == 1);
        if (r.has(a.symbol)) throw std::runtime_error("angle " + a.name + " appears outside sin/cos(" + a.name + " + ...)");
    }
    return r;
}

}  // namespace bristlebot
