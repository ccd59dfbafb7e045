#include "Png.h"

#include <fcntl.h>
#include <png.h>
#include <zlib.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <exception>

#include "RenderError.h"
#include "ScanlineDeflate.h"

namespace hopperlab::render {

namespace {

std::string errnoText(int code) { return std::strerror(code); }

void putBigEndian(std::uint8_t* to, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) to[i] = std::uint8_t(v >> (24 - 8 * i));
}

// PNG chunks (length, type, data, CRC) into a file; the first write error
// is kept (errno) and later writes are skipped.
class ChunkWriter {
public:
    explicit ChunkWriter(FILE* file) : file_(file) {}
    void raw(const void* data, std::size_t size) {
        if (error_ == 0 && size > 0 && std::fwrite(data, 1, size, file_) != size) error_ = errno != 0 ? errno : EIO;
    }
    void chunk(const char type[4], const std::uint8_t* data, std::size_t size) {
        std::uint8_t head[8];
        putBigEndian(head, std::uint32_t(size));
        std::memcpy(head + 4, type, 4);
        uLong crc = crc32_z(crc32(0, nullptr, 0), head + 4, 4);
        if (size > 0) crc = crc32_z(crc, data, size);  // a null `data` would restart the CRC
        std::uint8_t tail[4];
        putBigEndian(tail, std::uint32_t(crc));
        raw(head, 8);
        raw(data, size);
        raw(tail, 4);
    }
    int error() const { return error_; }

private:
    FILE* file_;
    int error_ = 0;
};

}  // namespace

void writePngAtomically(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != 4 * static_cast<size_t>(image.width) * static_cast<size_t>(image.height)) {
        throw RenderError("cannot write " + path + ": image is " + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) +
                          " bytes");
    }
    // Same folder as the target, so rename() is atomic (no cross-device move);
    // the pid keeps two processes writing the same figure from sharing it.
    // Created new (O_EXCL), never through a link planted at that name
    // (O_NOFOLLOW), as every file the application creates (DurableFile.h).
    const std::string temporary = path + ".tmp." + std::to_string(getpid());
    ::unlink(temporary.c_str());  // what this pid's name may hold from a killed process, never followed
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    FILE* file = fd < 0 ? nullptr : ::fdopen(fd, "wb");
    if (file == nullptr) {
        const int error = errno;
        if (fd >= 0) ::close(fd);
        throw RenderError("cannot write " + path + ": " + errnoText(error));
    }

    // RGB without the alpha channel when every pixel is opaque (every figure
    // is): a quarter less data to compress (ScanlineDeflate.h, made for
    // flat-coloured drawings; experiments/README.md, `movie`, has what a frame costs).
    bool opaque = true;
    {
        // Two pixels' alpha bytes (the 4th and 8th) at a time.
        const std::uint8_t* p = image.rgba.data();
        const std::size_t n = image.rgba.size();
        constexpr std::uint64_t kAlpha =
            std::endian::native == std::endian::little ? 0xff000000ff000000ull : 0x000000ff000000ffull;
        std::size_t i = 0;
        for (std::uint64_t word; i + 8 <= n && opaque; i += 8) {
            std::memcpy(&word, p + i, 8);
            opaque = (word & kAlpha) == kAlpha;
        }
        for (i += 3; i < n && opaque; i += 4) opaque = p[i] == 255;
    }
    ChunkWriter png(file);
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.raw(kSignature, sizeof kSignature);
    std::uint8_t header[13] = {};
    putBigEndian(header, std::uint32_t(image.width));
    putBigEndian(header + 4, std::uint32_t(image.height));
    header[8] = 8;                // bits per channel
    header[9] = opaque ? 2 : 6;   // RGB or RGBA; compression, filter and interlace methods 0
    png.chunk("IHDR", header, sizeof header);
    std::string encodeError;
    try {
        deflateScanlines(image, !opaque,
                         [&](const std::uint8_t* data, std::size_t size) { png.chunk("IDAT", data, size); });
    } catch (const std::exception& e) {
        encodeError = e.what();
    }
    png.chunk("IEND", nullptr, 0);
    // Flush errors (a full disk) surface at fflush/fclose, not at fwrite.
    const int writeError = png.error();
    const int flushError = std::fflush(file) != 0 ? errno : 0;
    const int closeError = std::fclose(file) != 0 ? errno : 0;
    if (!encodeError.empty() || writeError != 0 || flushError != 0 || closeError != 0) {
        std::remove(temporary.c_str());
        const std::string reason = !encodeError.empty() ? encodeError
                                   : errnoText(writeError != 0   ? writeError
                                               : flushError != 0 ? flushError
                                                                 : closeError);
        throw RenderError("cannot write " + path + ": " + reason);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const int renameError = errno;
        std::remove(temporary.c_str());
        throw RenderError("cannot write " + path + ": " + errnoText(renameError));
    }
}

Image readPngFile(const std::string& path) {
    FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw RenderError("cannot read " + path + ": " + errnoText(errno));
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    Image image;
    bool ok = png_image_begin_read_from_stdio(&png, file) != 0;
    if (ok) {
        png.format = PNG_FORMAT_RGBA;
        image.width = static_cast<int>(png.width);
        image.height = static_cast<int>(png.height);
        image.rgba.resize(PNG_IMAGE_SIZE(png));
        ok = png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) != 0;
    }
    const std::string message = png.message;
    png_image_free(&png);
    std::fclose(file);
    if (!ok) throw RenderError("cannot read " + path + ": " + message);
    return image;
}

}  // namespace hopperlab::render
