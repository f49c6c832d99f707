#include "emit/latex_text.h"

#include "base/user_text.h"

namespace bristlebot {

std::string latex_text(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool control = false;
        const std::size_t n = utf8_char(text, i, control);
        const char ch = text[i];
        i += n == 0 ? 1 : n;
        if (control) {
            out += ' ';
            continue;
        }
        if (n != 1) {
            out += '?';
            continue;
        }
        switch (ch) {
            case '#': case '$': case '%': case '&': case '_': case '{': case '}':
                out += '\\';
                out += ch;
                break;
            case '~': out += "\\textasciitilde{}"; break;
            case '^': out += "\\textasciicircum{}"; break;
            case '\\': out += "\\textbackslash{}"; break;
            case '<': out += "\\textless{}"; break;
            case '>': out += "\\textgreater{}"; break;
            case '|': out += "\\textbar{}"; break;
            // TeX's ligatures would turn x'' into a closing double quote, `` into an
            // opening one and -- into a dash: an empty group after the first character
            // keeps each as typed.
            case '\'': case '`': case '-':
                out += ch;
                if (i < text.size() && (text[i] == '\'' || text[i] == '`' || text[i] == '-')) out += "{}";
                break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace bristlebot
