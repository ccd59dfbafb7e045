#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

namespace hopperlab::render {

// Decodes UTF-8 into code points; a malformed byte becomes U+FFFD so a bad
// label shows a replacement box instead of cutting the rest of the text.
inline std::vector<std::uint32_t> decodeUtf8(std::string_view text) {
    std::vector<std::uint32_t> codePoints;
    codePoints.reserve(text.size());
    size_t i = 0;
    while (i < text.size()) {
        const auto lead = static_cast<unsigned char>(text[i]);
        int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3
                   : (lead >> 3) == 0x1E ? 4 : 0;
        std::uint32_t value = length == 1 ? lead : length == 2 ? (lead & 0x1F)
                            : length == 3 ? (lead & 0x0F) : (lead & 0x07);
        bool valid = length > 0 && i + length <= text.size();
        for (int k = 1; valid && k < length; ++k) {
            const auto next = static_cast<unsigned char>(text[i + k]);
            valid = (next & 0xC0) == 0x80;
            value = (value << 6) | (next & 0x3F);
        }
        codePoints.push_back(valid ? value : 0xFFFD);
        i += valid ? length : 1;
    }
    return codePoints;
}

}  // namespace hopperlab::render
