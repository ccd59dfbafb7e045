#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>

#include "RenderApi.h"

namespace hopperlab::render {

// The image data of a PNG (what its IDAT chunks carry): the rows as PNG
// scanlines (filter type 0, 8-bit RGB, or RGBA when `rgba`), compressed as
// one zlib stream (RFC 1950/1951).
//
// A figure is mostly flat colour, so the only copies looked for are of the
// pixel to the left and of the pixel above (deflate distances of one pixel
// and of one scanline): a run costs a few 8-byte compares per 258 bytes
// instead of zlib's per-byte hashing and window sliding. On the default
// scene's 700 x 1400 film frames that takes about 2 ms a frame against 8-9
// for libpng's fast mode (zlib level 3, no filter; level 1, Z_RLE,
// Z_FILTERED and the Sub, Up and Paeth filters were no faster, 7.5-15 ms),
// and the files come out about 10% smaller; the golden plots are within about 10% of libpng's size
// either way, a page of text alone half as large again. Each block (about
// 512 KiB of scanlines) takes the Huffman codes of its own symbols, or is
// stored when that is not longer, so the stream is never more than the raw
// scanlines, 5 bytes per stored piece of up to 65535 of them, and 6 bytes of
// zlib header and checksum.
//
// `sink` receives the stream in order, in pieces of 256 KiB or more (the
// last may be shorter); it may throw, which ends the encoding.
void deflateScanlines(const Image& image, bool rgba,
                      const std::function<void(const std::uint8_t* data, std::size_t size)>& sink);

}  // namespace hopperlab::render
