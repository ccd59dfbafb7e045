#pragma once
#include <string>
#include <vector>

namespace hopperlab {

// An animated PNG (APNG, which browsers, ffmpeg and most image viewers
// play) from PNG files of one size and pixel format, shown in the given
// order at `fps` frames per second, looping. Each frame's compressed image
// data is taken over as it is (no decoding): the first frame's IDAT chunks
// stay IDAT, so a viewer without APNG shows it as a still; the others
// become fdAT chunks, each frame preceded by its fcTL. Throws
// std::runtime_error naming the frame that is not a PNG or differs in size
// or format from the first.
std::string animatedPng(const std::vector<std::string>& framePngs, const std::vector<std::string>& frameNames,
                        int fps);

// The check animatedPng makes of its frames, for a film of any format: each
// is a whole PNG (signature, IHDR first, image data, every chunk's CRC right,
// IEND) of the first frame's size and pixel format. Throws
// std::runtime_error naming the first frame that is not.
void checkPngFrames(const std::vector<std::string>& framePngs, const std::vector<std::string>& frameNames);

// CRC-32 of PNG chunks (ISO 3309, as the PNG specification gives it).
unsigned long pngCrc(const unsigned char* data, std::size_t size, unsigned long crc = 0);

}  // namespace hopperlab
