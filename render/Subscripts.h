#pragma once
// Where a text's subscripts are (the rule is the one RenderApi.h states
// above PlotSpec). Pure code-point logic, so tests can check the rule
// without drawing.

#include <cstdint>
#include <vector>

namespace hopperlab::render {

// Letters a label may use before or as a one-character subscript: Latin
// (with its accented and extended forms), Greek and Cyrillic. Digits are
// not letters here.
inline bool isSubscriptLetter(std::uint32_t c) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) return true;
    if (c == 0xAA || c == 0xB5 || c == 0xBA) return true;                 // ª, micro sign µ, º
    if ((c >= 0xC0 && c <= 0x24F) && c != 0xD7 && c != 0xF7) return true;  // Latin-1 and Latin Extended, not × ÷
    if (c >= 0x250 && c <= 0x2AF) return true;                             // IPA
    if (c >= 0x370 && c <= 0x3FF) {
        // Greek, less its punctuation and accents (͵ ; ΄ ΅ · ϶).
        return c != 0x375 && c != 0x37E && c != 0x384 && c != 0x385 && c != 0x387 && c != 0x3F6;
    }
    if ((c >= 0x400 && c <= 0x481) || (c >= 0x48A && c <= 0x52F)) return true;  // Cyrillic
    if (c >= 0x1E00 && c <= 0x1FFF) return true;                                 // Latin and Greek extended
    return false;
}

inline bool isSubscriptDigit(std::uint32_t c) { return c >= '0' && c <= '9'; }

// A stretch of text drawn at one size: the base size, or the subscript size.
struct TextSpan {
    std::vector<std::uint32_t> codePoints;
    bool subscript = false;
};

// Splits text into base and subscript spans, dropping the "_", "{" and "}"
// that mark subscripts. "_{...}" makes what the braces hold a subscript (up
// to the first "}"; without one the "_" is printed). "_" and one letter or
// digit make a subscript when a letter stands before the "_" and neither a
// letter, a digit nor "_" follows that character, as in "G_D", "r_w = 0.16 m"
// or "μ_w". The word before the "_" must not itself follow a "_": in an
// identifier such as "a_b_c" every "_" stays. All other "_" are printed.
inline std::vector<TextSpan> splitSubscripts(const std::vector<std::uint32_t>& text) {
    std::vector<TextSpan> spans;
    const auto append = [&](std::uint32_t c, bool subscript) {
        if (spans.empty() || spans.back().subscript != subscript) spans.push_back({{}, subscript});
        spans.back().codePoints.push_back(c);
    };
    const auto wordChar = [](std::uint32_t c) { return isSubscriptLetter(c) || isSubscriptDigit(c); };
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t c = text[i];
        if (c != '_') {
            append(c, false);
            continue;
        }
        if (i + 1 < n && text[i + 1] == '{') {
            std::size_t close = i + 2;
            while (close < n && text[close] != '}') ++close;
            if (close < n) {
                for (std::size_t k = i + 2; k < close; ++k) append(text[k], true);
                i = close;
                continue;
            }
        } else if (i > 0 && isSubscriptLetter(text[i - 1]) && i + 1 < n && wordChar(text[i + 1]) &&
                   (i + 2 >= n || !(wordChar(text[i + 2]) || text[i + 2] == '_'))) {
            std::size_t wordStart = i - 1;
            while (wordStart > 0 && wordChar(text[wordStart - 1])) --wordStart;
            if (wordStart == 0 || text[wordStart - 1] != '_') {
                append(text[i + 1], true);
                ++i;
                continue;
            }
        }
        append(c, false);
    }
    return spans;
}

}  // namespace hopperlab::render
