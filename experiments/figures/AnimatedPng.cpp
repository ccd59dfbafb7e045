#include "figures/AnimatedPng.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace hopperlab {

namespace {

const std::string kSignature("\x89PNG\r\n\x1a\n", 8);

struct Chunk {
    std::string type;
    std::string data;
};

std::uint32_t bigEndian(const std::string& s, std::size_t at) {
    const auto* b = reinterpret_cast<const unsigned char*>(s.data() + at);
    return std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | std::uint32_t(b[3]);
}

void putBigEndian(std::string& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out += char((v >> shift) & 0xff);
}

void putBigEndian16(std::string& out, std::uint16_t v) {
    out += char(v >> 8);
    out += char(v & 0xff);
}

// Every chunk of a PNG file, its CRC checked.
std::vector<Chunk> chunksOf(const std::string& png, const std::string& name) {
    if (png.compare(0, kSignature.size(), kSignature) != 0) throw std::runtime_error(name + ": not a PNG file");
    std::vector<Chunk> chunks;
    std::size_t at = kSignature.size();
    while (at + 12 <= png.size()) {
        const std::uint32_t length = bigEndian(png, at);
        if (at + 12 + std::size_t(length) > png.size()) break;
        Chunk c{png.substr(at + 4, 4), png.substr(at + 8, length)};
        const unsigned long crc = pngCrc(reinterpret_cast<const unsigned char*>(png.data() + at + 4), length + 4);
        if (crc != bigEndian(png, at + 8 + length)) throw std::runtime_error(name + ": damaged PNG (CRC of " + c.type + ")");
        chunks.push_back(std::move(c));
        at += 12 + length;
        if (chunks.back().type == "IEND") return chunks;
    }
    throw std::runtime_error(name + ": truncated PNG (no IEND)");
}

// The chunks of every frame, each frame checked as checkPngFrames says.
std::vector<std::vector<Chunk>> framesOf(const std::vector<std::string>& frames, const std::vector<std::string>& names) {
    auto nameOf = [&](std::size_t f) { return f < names.size() ? names[f] : "frame " + std::to_string(f); };
    std::vector<std::vector<Chunk>> chunks;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const std::string name = nameOf(f);
        chunks.push_back(chunksOf(frames[f], name));
        const std::vector<Chunk>& c = chunks.back();
        if (c.empty() || c[0].type != "IHDR" || c[0].data.size() != 13)
            throw std::runtime_error(name + ": PNG without its header");
        if (std::none_of(c.begin(), c.end(), [](const Chunk& k) { return k.type == "IDAT"; }))
            throw std::runtime_error(name + ": PNG without image data");
        if (c[0].data != chunks[0][0].data)
            throw std::runtime_error(name + ": differs in size or pixel format from " + nameOf(0));
    }
    return chunks;
}

void putChunk(std::string& out, const std::string& type, const std::string& data) {
    putBigEndian(out, std::uint32_t(data.size()));
    const std::string body = type + data;
    out += body;
    putBigEndian(out, std::uint32_t(pngCrc(reinterpret_cast<const unsigned char*>(body.data()), body.size())));
}

}  // namespace

unsigned long pngCrc(const unsigned char* data, std::size_t size, unsigned long crc) {
    static const std::array<unsigned long, 256> table = [] {
        std::array<unsigned long, 256> t{};
        for (unsigned long n = 0; n < 256; ++n) {
            unsigned long c = n;
            for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320UL ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    crc ^= 0xffffffffUL;
    for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
    return crc ^ 0xffffffffUL;
}

void checkPngFrames(const std::vector<std::string>& frames, const std::vector<std::string>& names) {
    framesOf(frames, names);
}

std::string animatedPng(const std::vector<std::string>& frames, const std::vector<std::string>& names, int fps) {
    if (frames.empty()) throw std::runtime_error("no frames to animate");
    if (fps < 1 || fps > 1000) throw std::runtime_error("frames per second must be 1 to 1000");
    const std::vector<std::vector<Chunk>> frameChunks = framesOf(frames, names);
    const std::string& header = frameChunks[0][0].data;
    std::string out = kSignature;
    putChunk(out, "IHDR", header);
    std::string control;  // acTL: frame count, plays (0: loop for ever)
    putBigEndian(control, std::uint32_t(frames.size()));
    putBigEndian(control, 0);
    putChunk(out, "acTL", control);
    std::uint32_t sequence = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const std::vector<Chunk>& chunks = frameChunks[f];
        // fcTL: the frame covers the whole image at (0, 0), shows for 1/fps s,
        // and replaces what was there (dispose none, blend source).
        std::string frameControl;
        putBigEndian(frameControl, sequence++);
        frameControl += header.substr(0, 8);  // width, height
        putBigEndian(frameControl, 0);
        putBigEndian(frameControl, 0);
        putBigEndian16(frameControl, 1);
        putBigEndian16(frameControl, std::uint16_t(fps));
        frameControl += '\0';
        frameControl += '\0';
        putChunk(out, "fcTL", frameControl);
        for (const Chunk& c : chunks) {
            if (c.type == "PLTE" && f == 0) putChunk(out, "PLTE", c.data);
            if (c.type != "IDAT") continue;
            if (f == 0) {
                putChunk(out, "IDAT", c.data);
            } else {
                std::string data;
                putBigEndian(data, sequence++);
                putChunk(out, "fdAT", data + c.data);
            }
        }
    }
    putChunk(out, "IEND", "");
    return out;
}

}  // namespace hopperlab
