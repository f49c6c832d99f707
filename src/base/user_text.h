// User text (titles, names, paths, option values) as it may appear in a
// message or in a file of another language. The grammar here is UTF-8
// (RFC 3629): a character is one well-formed UTF-8 sequence; a byte that
// does not begin one (a stray continuation byte, an overlong or surrogate
// form, a truncated sequence) is "invalid". Control characters are C0
// (U+0000..U+001F), DEL (U+007F) and C1 (U+0080..U+009F).
//
// The language modules of src/emit (gnuplot_text.h, latex_text.h, ...) use
// utf8_char to walk text; the one place that prints error lines
// (src/cli/main.cpp, the Python bindings) uses message_line, so that no
// message spans lines, carries a control byte or echoes a 5000-character
// path whole.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace bristlebot {

// Length (1..4) of the well-formed UTF-8 character at text[i], or 0 if the
// byte there does not begin one. `control` is set for C0, DEL and C1.
inline std::size_t utf8_char(const std::string& text, std::size_t i, bool& control) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    control = false;
    if (b < 0x80) {
        control = b < 0x20 || b == 0x7f;
        return 1;
    }
    std::size_t n = 0;
    unsigned long cp = 0;
    if (b >= 0xc2 && b <= 0xdf) n = 2, cp = b & 0x1f;
    else if (b >= 0xe0 && b <= 0xef) n = 3, cp = b & 0x0f;
    else if (b >= 0xf0 && b <= 0xf4) n = 4, cp = b & 0x07;
    else return 0;
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xc0) != 0x80) return 0;
        cp = (cp << 6) | (byte(i + k) & 0x3f);
    }
    // Overlong forms, surrogates and code points above U+10FFFF are not characters.
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff)) || (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    control = cp >= 0x80 && cp <= 0x9f;
    return n;
}

// Walks `text` character by character: `character(i, n)` for each well-formed
// printable UTF-8 character of n bytes at i, `replaced(i, n)` for each control
// character (n its length) or byte that begins none (n = 1).
template <class Character, class Replaced>
void for_each_character(const std::string& text, Character character, Replaced replaced) {
    for (std::size_t i = 0; i < text.size();) {
        bool control = false;
        const std::size_t n = utf8_char(text, i, control);
        const std::size_t step = n == 0 ? 1 : n;
        if (n == 0 || control) replaced(i, step);
        else character(i, n);
        i += step;
    }
}

// text with every control character and invalid byte written as an escape
// (\n, \r, \t, \xHH per byte); backslash stays as it is, so the result reads
// like what the user typed and is one line of printable characters.
inline std::string printable(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        bool control = false;
        const std::size_t n = utf8_char(text, i, control);
        if (n > 0 && !control) {
            out.append(text, i, n);
            i += n;
            continue;
        }
        const std::size_t bytes = n > 0 ? n : 1;
        for (std::size_t k = 0; k < bytes; ++k) {
            const unsigned char b = static_cast<unsigned char>(text[i + k]);
            if (b == '\n') out += "\\n";
            else if (b == '\r') out += "\\r";
            else if (b == '\t') out += "\\t";
            else {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\x%02X", b);
                out += buf;
            }
        }
        i += bytes;
    }
    return out;
}

// At most `limit` bytes of printable(text): a longer text keeps its head and
// tail around "...", cut at character boundaries.
inline std::string shortened(const std::string& text, std::size_t limit = 80) {
    const std::string p = printable(text);
    if (p.size() <= limit || limit < 8) return p;
    const auto boundary = [&](std::size_t k) {  // back to the start of a UTF-8 character
        while (k > 0 && (static_cast<unsigned char>(p[k]) & 0xc0) == 0x80) --k;
        return k;
    };
    // The head ends and the tail starts on a character boundary, the tail's moving
    // forward, so that the result never exceeds `limit` (found by fuzz_escape).
    const std::size_t head = boundary((limit - 3) / 2);
    std::size_t tail = p.size() - (limit - 3 - head);
    while (tail < p.size() && (static_cast<unsigned char>(p[tail]) & 0xc0) == 0x80) ++tail;
    return p.substr(0, head) + "..." + p.substr(tail);
}

// One message line of at most `limit` bytes: printable, every word (a run
// without spaces: a path, a number, an option value) longer than 100 bytes
// shortened. A line still too long gives up bytes from its longest words
// first, down to 32 bytes each: those are the user's own text (a deep
// path, a long value), which the user already has, while the message's
// words after them say what is wrong. Only then is the line itself cut.
inline std::string message_line(const std::string& text, std::size_t limit = 280) {
    const std::string p = printable(text);
    std::vector<std::string> words;
    for (std::size_t i = 0; i <= p.size();) {
        const std::size_t end = p.find(' ', i);
        const std::size_t stop = end == std::string::npos ? p.size() : end;
        const std::string word = p.substr(i, stop - i);
        words.push_back(word.size() > 100 ? shortened(word, 100) : word);
        i = stop + 1;
    }
    const auto line_size = [&] {
        std::size_t n = words.size() - 1;  // the spaces
        for (const std::string& w : words) n += w.size();
        return n;
    };
    constexpr std::size_t shortest_word = 32;
    for (std::size_t size = line_size(); size > limit;) {
        std::size_t longest = 0;
        for (std::size_t k = 1; k < words.size(); ++k)
            if (words[k].size() > words[longest].size()) longest = k;  // the first of equals: deterministic
        if (words[longest].size() <= shortest_word) break;
        const std::size_t excess = size - limit;
        const std::size_t target = words[longest].size() > shortest_word + excess ? words[longest].size() - excess : shortest_word;
        words[longest] = shortened(words[longest], target);  // target < its size: each pass shortens
        size = line_size();
    }
    std::string out;
    for (std::size_t k = 0; k < words.size(); ++k) {
        if (k) out += ' ';
        out += words[k];
    }
    return out.size() > limit ? shortened(out, limit) : out;
}

}  // namespace bristlebot
