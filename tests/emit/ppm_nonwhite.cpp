// Counts non-white pixels of a binary PPM (P6) image; exit 1 if fewer than
// argv[2] (default 100), i.e. the page rendered blank.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

static bool token(std::istream& in, std::string& t) {
    t.clear();
    char ch;
    while (in.get(ch)) {
        if (ch == '#') {
            std::string rest;
            std::getline(in, rest);
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(ch))) {
            if (!t.empty()) return true;
            continue;
        }
        t += ch;
    }
    return !t.empty();
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: ppm_nonwhite FILE.ppm [MIN]\n";
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    std::string magic, w, h, maxval;
    if (!token(in, magic) || magic != "P6" || !token(in, w) || !token(in, h) || !token(in, maxval)) {
        std::cerr << argv[1] << ": not a binary PPM\n";
        return 2;
    }
    const long width = std::stol(w), height = std::stol(h), maxv = std::stol(maxval);
    if (maxv > 255) {
        std::cerr << "16-bit PPM not supported\n";
        return 2;
    }
    std::vector<unsigned char> px(static_cast<std::size_t>(width * height * 3));
    in.read(reinterpret_cast<char*>(px.data()), static_cast<std::streamsize>(px.size()));
    if (in.gcount() != static_cast<std::streamsize>(px.size())) {
        std::cerr << "truncated PPM\n";
        return 2;
    }
    long dark = 0;
    for (std::size_t i = 0; i < px.size(); i += 3)
        if (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200) ++dark;
    const long min = argc > 2 ? std::atol(argv[2]) : 100;
    std::cout << dark << " non-white pixels of " << width * height << "\n";
    return dark >= min ? 0 : 1;
}
