#include "ScanlineDeflate.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <vector>

namespace hopperlab::render {

namespace {

constexpr int kLiteralCodes = 286;  // 0-255 bytes, 256 end of block, 257-285 lengths
constexpr int kDistanceCodes = 30;
constexpr int kEndOfBlock = 256;
constexpr unsigned kMinMatch = 3, kMaxMatch = 258;
constexpr std::size_t kMaxDistance = 32768;
// Scanlines per block: about 512 KiB of them (at least one), so a block's
// codes follow the picture and the symbols of one block stay small.
constexpr std::size_t kBlockBytes = std::size_t(1) << 19;
// The sink is called once this much compressed data has gathered.
constexpr std::size_t kPieceBytes = std::size_t(1) << 18;

// RFC 1951, 3.2.5: lengths 3..258 as codes 257..285 with extra bits.
constexpr std::array<unsigned, 29> kLengthBase{3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                               31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<unsigned, 29> kLengthExtra{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
// Each code's lengths end where the next code's begin (the last two overlap at 258).
static_assert([] {
    for (std::size_t c = 0; c + 2 < kLengthBase.size(); ++c)
        if (kLengthBase[c] + (1u << kLengthExtra[c]) != kLengthBase[c + 1]) return false;
    return kLengthBase[27] + (1u << kLengthExtra[27]) - 1 == 258;
}());

struct DistanceCode {
    unsigned code, extraBits, extraValue;
};

// RFC 1951, 3.2.5: distance 1..32768 as its code and extra bits.
DistanceCode distanceCode(std::size_t distance) {
    if (distance <= 4) return {unsigned(distance - 1), 0, 0};
    const unsigned d = unsigned(distance - 1);
    const unsigned k = unsigned(std::bit_width(d)) - 1;  // floor(log2(d)), >= 2
    return {2 * k + ((d >> (k - 1)) & 1), k - 1, d & ((1u << (k - 1)) - 1)};
}

unsigned reverseBits(unsigned code, unsigned length) {
    unsigned reversed = 0;
    for (unsigned i = 0; i < length; ++i, code >>= 1) reversed = (reversed << 1) | (code & 1);
    return reversed;
}

// Huffman code lengths of at most `limit` bits for the symbols of nonzero
// frequency (at least two of them, so the code is complete, as inflate
// requires). Too deep a tree is rebuilt from halved frequencies, which
// flattens it: all frequencies 1 give depth ceil(log2 n), within any limit
// used here.
void huffmanLengths(std::vector<std::uint64_t> freq, unsigned limit, std::uint8_t* lengths) {
    constexpr int kMaxSymbols = kLiteralCodes;
    const int n = int(freq.size());
    std::array<int, kMaxSymbols> leaf{};
    std::array<std::uint64_t, kMaxSymbols> weight{};  // of the merged nodes, in the order made
    std::array<int, 2 * kMaxSymbols> parent{};        // leaves 0..n-1, merged nodes n..
    for (;;) {
        // Two queues (van Leeuwen): the leaves by frequency, and the merged
        // nodes, which are made in order of weight, so no heap is needed.
        int leaves = 0;
        for (int s = 0; s < n; ++s)
            if (freq[s] > 0) leaf[leaves++] = s;
        std::stable_sort(leaf.begin(), leaf.begin() + leaves, [&](int a, int b) { return freq[a] < freq[b]; });
        int nextLeaf = 0, nextMerged = 0, merged = 0;
        const auto takeSmallest = [&](std::uint64_t& w) {
            if (nextLeaf < leaves && (nextMerged == merged || freq[leaf[nextLeaf]] <= weight[nextMerged])) {
                w = freq[leaf[nextLeaf]];
                return leaf[nextLeaf++];
            }
            w = weight[nextMerged];
            return n + nextMerged++;
        };
        for (int k = 1; k < leaves; ++k) {
            std::uint64_t wa, wb;
            const int a = takeSmallest(wa), b = takeSmallest(wb);
            parent[a] = parent[b] = n + merged;
            weight[merged++] = wa + wb;
        }
        // The root is the last merged node; each node's parent comes after it.
        std::array<unsigned, 2 * kMaxSymbols> depth{};
        for (int v = n + merged - 2; v >= n; --v) depth[v] = depth[parent[v]] + 1;
        unsigned deepest = 0;
        for (int s = 0; s < n; ++s) {
            lengths[s] = freq[s] > 0 ? std::uint8_t(depth[parent[s]] + 1) : 0;
            deepest = std::max<unsigned>(deepest, lengths[s]);
        }
        if (deepest <= limit) return;
        for (auto& f : freq)
            if (f > 0) f = (f >> 1) | 1;
    }
}

// RFC 1951, 3.2.2: canonical codes for the lengths, bit-reversed for output.
void canonicalCodes(const std::uint8_t* lengths, int n, unsigned* codes) {
    std::array<unsigned, 16> count{}, next{};
    for (int s = 0; s < n; ++s) ++count[lengths[s]];
    count[0] = 0;
    unsigned code = 0;
    for (int bits = 1; bits < 16; ++bits) {
        code = (code + count[bits - 1]) << 1;
        next[bits] = code;
    }
    for (int s = 0; s < n; ++s) codes[s] = lengths[s] ? reverseBits(next[lengths[s]]++, lengths[s]) : 0;
}

// At least two symbols with a code, so every code is complete.
void keepTwoCodes(std::vector<std::uint64_t>& freq) {
    int used = 0;
    for (auto f : freq) used += f > 0;
    for (std::size_t s = 0; s < freq.size() && used < 2; ++s)
        if (freq[s] == 0) freq[s] = 1, ++used;
}

// How many bytes of a and b agree, up to limit.
inline unsigned matchLength(const std::uint8_t* a, const std::uint8_t* b, unsigned limit) {
    unsigned n = 0;
    if constexpr (std::endian::native == std::endian::little) {
        for (; n + 8 <= limit; n += 8) {
            std::uint64_t x, y;
            std::memcpy(&x, a + n, 8);
            std::memcpy(&y, b + n, 8);
            if (const std::uint64_t diff = x ^ y; diff != 0) return n + unsigned(std::countr_zero(diff)) / 8;
        }
    }
    while (n < limit && a[n] == b[n]) ++n;
    return n;
}

// Adler-32 (RFC 1950) of data after `adler`, the value zlib's adler32()
// gives, 32 bytes at a time in sums the compiler vectorises (zlib's loop
// goes byte by byte: a third of the encoding's time, three times this).
std::uint32_t adler32Of(std::uint32_t adler, const std::uint8_t* data, std::size_t size) {
    constexpr std::uint32_t kBase = 65521;
    // 173 groups: the sums stay below 2^32 (zlib's bound is 5552 bytes).
    constexpr std::size_t kGroup = 32, kMaxRun = 173 * kGroup;
    std::uint32_t a = adler & 0xffff, b = adler >> 16;
    while (size > 0) {
        std::size_t run = std::min(size, kMaxRun);
        size -= run;
        for (; run >= kGroup; run -= kGroup, data += kGroup) {
            // Byte i of the group adds to a once and to b (kGroup - i) times.
            std::uint32_t sum = 0, weighted = 0;
            for (std::size_t i = 0; i < kGroup; ++i) {
                sum += data[i];
                weighted += std::uint32_t(kGroup - i) * data[i];
            }
            b += std::uint32_t(kGroup) * a + weighted;
            a += sum;
        }
        for (; run > 0; --run) b += a += *data++;
        a %= kBase;
        b %= kBase;
    }
    return b << 16 | a;
}

class BitWriter {
public:
    explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out) {}
    // At most 32 bits at a time.
    void put(std::uint64_t bits, unsigned count) {
        buffer_ |= bits << used_;
        used_ += count;
        if (used_ >= 32) {
            const std::uint8_t bytes[4] = {std::uint8_t(buffer_), std::uint8_t(buffer_ >> 8),
                                           std::uint8_t(buffer_ >> 16), std::uint8_t(buffer_ >> 24)};
            out_.insert(out_.end(), bytes, bytes + 4);
            buffer_ >>= 32;
            used_ -= 32;
        }
    }
    // Pads with zero bits to a whole byte and writes out every whole byte.
    void align() {
        put(0, (8 - used_ % 8) % 8);
        while (used_ > 0) {
            out_.push_back(std::uint8_t(buffer_));
            buffer_ >>= 8;
            used_ -= 8;
        }
    }

private:
    std::vector<std::uint8_t>& out_;
    std::uint64_t buffer_ = 0;
    unsigned used_ = 0;
};

class Deflater {
public:
    Deflater(std::size_t rowBytes, unsigned pixelBytes, std::vector<std::uint8_t>& out,
             std::vector<std::uint32_t>& symbols)
        : rowBytes_(rowBytes), pixelBytes_(pixelBytes), out_(out), bits_(out), left_(distanceCode(pixelBytes)),
          // A scanline longer than deflate's window is never copied from above.
          up_(distanceCode(rowBytes <= kMaxDistance ? rowBytes : pixelBytes)), upAllowed_(rowBytes <= kMaxDistance),
          symbols_(symbols) {
        for (unsigned len = kMinMatch; len <= kMaxMatch; ++len) {
            unsigned c = 0;
            while (c + 1 < kLengthBase.size() && kLengthBase[c + 1] <= len) ++c;
            lengthCode_[len] = std::uint8_t(c);
        }
    }

    // Compresses data[begin, end); data[0, begin) is what came before it in
    // the stream (none, or the scanline before), for copies to refer to.
    void block(const std::uint8_t* data, std::size_t begin, std::size_t end, bool final) {
        symbols_.clear();
        std::vector<std::uint64_t> literalFreq(kLiteralCodes, 0), distanceFreq(kDistanceCodes, 0);
        std::uint64_t leftCopies = 0, upCopies = 0, lengthExtraBits = 0;
        for (std::size_t p = begin; p < end;) {
            const unsigned limit = unsigned(std::min<std::size_t>(kMaxMatch, end - p));
            unsigned best = p >= pixelBytes_ ? matchLength(data + p, data + p - pixelBytes_, limit) : 0;
            bool up = false;
            if (upAllowed_ && best < limit && p >= rowBytes_) {
                const unsigned above = matchLength(data + p, data + p - rowBytes_, limit);
                if (above > best) best = above, up = true;
            }
            if (best >= kMinMatch) {
                symbols_.push_back(0x80000000u | best << 1 | unsigned(up));
                const unsigned c = lengthCode_[best];
                ++literalFreq[257 + c];
                lengthExtraBits += kLengthExtra[c];
                ++(up ? upCopies : leftCopies);
                p += best;
            } else {
                symbols_.push_back(data[p]);
                ++literalFreq[data[p]];
                ++p;
            }
        }
        literalFreq[kEndOfBlock] = 1;
        distanceFreq[left_.code] += leftCopies;
        distanceFreq[up_.code] += upCopies;
        keepTwoCodes(literalFreq);
        keepTwoCodes(distanceFreq);

        std::uint8_t lengths[kLiteralCodes + kDistanceCodes];
        huffmanLengths(literalFreq, 15, lengths);
        huffmanLengths(distanceFreq, 15, lengths + kLiteralCodes);
        // The code lengths themselves, sent one code-length symbol (0-15) each.
        std::vector<std::uint64_t> lengthFreq(19, 0);
        for (std::uint8_t l : lengths) ++lengthFreq[l];
        keepTwoCodes(lengthFreq);
        std::uint8_t lengthLengths[19];
        huffmanLengths(lengthFreq, 7, lengthLengths);
        static constexpr std::array<int, 19> kOrder{16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
        int sentLengthLengths = 19;
        while (sentLengthLengths > 4 && lengthLengths[kOrder[sentLengthLengths - 1]] == 0) --sentLengthLengths;

        std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * std::uint64_t(sentLengthLengths) + lengthExtraBits +
                             leftCopies * left_.extraBits + upCopies * up_.extraBits;
        for (std::uint8_t l : lengths) bits += lengthLengths[l];
        for (int s = 0; s < kLiteralCodes; ++s) bits += literalFreq[s] * lengths[s];
        for (int s = 0; s < kDistanceCodes; ++s) bits += distanceFreq[s] * lengths[kLiteralCodes + s];
        const std::size_t raw = end - begin;
        if (bits / 8 + 1 >= raw + 5 * ((raw + 65534) / 65535)) {
            stored(data + begin, raw, final);
            return;
        }

        unsigned lengthCodes[19], codes[kLiteralCodes + kDistanceCodes];
        canonicalCodes(lengthLengths, 19, lengthCodes);
        canonicalCodes(lengths, kLiteralCodes, codes);
        canonicalCodes(lengths + kLiteralCodes, kDistanceCodes, codes + kLiteralCodes);
        bits_.put(final ? 1 : 0, 1);
        bits_.put(2, 2);  // dynamic Huffman codes
        bits_.put(kLiteralCodes - 257, 5);
        bits_.put(kDistanceCodes - 1, 5);
        bits_.put(unsigned(sentLengthLengths - 4), 4);
        for (int i = 0; i < sentLengthLengths; ++i) bits_.put(lengthLengths[kOrder[i]], 3);
        for (std::uint8_t l : lengths) bits_.put(lengthCodes[l], lengthLengths[l]);

        // Each copy's length code and extra bits, then its distance code and extra bits.
        std::array<std::uint64_t, kMaxMatch + 1> lengthBits{};
        std::array<unsigned, kMaxMatch + 1> lengthCount{};
        for (unsigned len = kMinMatch; len <= kMaxMatch; ++len) {
            const unsigned c = lengthCode_[len], s = 257 + c;
            lengthBits[len] = codes[s] | std::uint64_t(len - kLengthBase[c]) << lengths[s];
            lengthCount[len] = lengths[s] + kLengthExtra[c];
        }
        const auto distanceBits = [&](const DistanceCode& d) {
            const unsigned s = kLiteralCodes + d.code;
            return std::pair{codes[s] | std::uint64_t(d.extraValue) << lengths[s], unsigned(lengths[s] + d.extraBits)};
        };
        const auto [leftBits, leftCount] = distanceBits(left_);
        const auto [upBits, upCount] = distanceBits(up_);
        for (std::uint32_t s : symbols_) {
            if (s & 0x80000000u) {
                const unsigned len = (s >> 1) & 0x1ff;
                bits_.put(lengthBits[len], lengthCount[len]);
                if (s & 1)
                    bits_.put(upBits, upCount);
                else
                    bits_.put(leftBits, leftCount);
            } else {
                bits_.put(codes[s], lengths[s]);
            }
        }
        bits_.put(codes[kEndOfBlock], lengths[kEndOfBlock]);
    }

    void finish() { bits_.align(); }

private:
    void stored(const std::uint8_t* data, std::size_t size, bool final) {
        do {
            const std::size_t piece = std::min<std::size_t>(size, 65535);
            size -= piece;
            bits_.put(final && size == 0 ? 1 : 0, 1);
            bits_.put(0, 2);  // stored
            bits_.align();
            const std::uint8_t header[4] = {std::uint8_t(piece), std::uint8_t(piece >> 8), std::uint8_t(~piece),
                                            std::uint8_t(~piece >> 8)};
            out_.insert(out_.end(), header, header + 4);
            out_.insert(out_.end(), data, data + piece);
            data += piece;
        } while (size > 0);
    }

    std::size_t rowBytes_;
    unsigned pixelBytes_;
    std::vector<std::uint8_t>& out_;
    BitWriter bits_;
    DistanceCode left_, up_;
    bool upAllowed_;
    std::vector<std::uint32_t>& symbols_;
    std::array<std::uint8_t, kMaxMatch + 1> lengthCode_{};
};

}  // namespace

void deflateScanlines(const Image& image, bool rgba,
                      const std::function<void(const std::uint8_t* data, std::size_t size)>& sink) {
    const unsigned pixelBytes = rgba ? 4 : 3;
    const std::size_t width = std::size_t(image.width), rowBytes = 1 + pixelBytes * width;
    const std::size_t rowsPerBlock = std::max<std::size_t>(1, kBlockBytes / rowBytes);
    // The scanline before the block (the block's first copies from above
    // refer to it), then the block's scanlines, as the stream has them.
    // Kept from one image to the next: a film's frames are one size, and
    // fresh buffers of this size would cost page faults and zeroing each time.
    thread_local std::vector<std::uint8_t> rows, out;
    thread_local std::vector<std::uint32_t> symbols;
    rows.resize((1 + rowsPerBlock) * rowBytes);
    out.clear();
    out.push_back(0x78);  // deflate, 32 KiB window
    out.push_back(0x01);  // fastest; (0x78 << 8 | 0x01) is a multiple of 31
    Deflater deflater(rowBytes, pixelBytes, out, symbols);
    std::uint32_t adler = 1;
    bool first = true;
    for (std::size_t top = 0, height = std::size_t(image.height); top < height; top += rowsPerBlock) {
        const std::size_t count = std::min(rowsPerBlock, height - top);
        if (!first) std::memcpy(rows.data(), rows.data() + rowsPerBlock * rowBytes, rowBytes);
        for (std::size_t r = 0; r < count; ++r) {
            std::uint8_t* to = rows.data() + (1 + r) * rowBytes;
            const std::uint8_t* from = image.rgba.data() + (top + r) * 4 * width;
            *to++ = 0;  // filter type 0: the bytes as they are
            if (rgba) {
                std::memcpy(to, from, 4 * width);
            } else {
                for (std::size_t x = 0; x < width; ++x, from += 4, to += 3) {
                    to[0] = from[0];
                    to[1] = from[1];
                    to[2] = from[2];
                }
            }
        }
        const std::size_t begin = rowBytes, end = (1 + count) * rowBytes;
        adler = adler32Of(adler, rows.data() + begin, end - begin);
        // The first block has nothing before it: its copies start inside it.
        const std::uint8_t* data = first ? rows.data() + rowBytes : rows.data();
        const std::size_t offset = first ? rowBytes : 0;
        deflater.block(data, begin - offset, end - offset, top + count == height);
        if (out.size() >= kPieceBytes) {
            sink(out.data(), out.size());
            out.clear();
        }
        first = false;
    }
    deflater.finish();
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(adler >> shift));
    sink(out.data(), out.size());
}

}  // namespace hopperlab::render
