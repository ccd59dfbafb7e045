#include "Png.h"

#include <png.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "RenderError.h"

namespace hopperlab::render {

namespace {

std::string errnoText(int code) { return std::strerror(code); }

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
    const std::string temporary = path + ".tmp." + std::to_string(getpid());
    FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) throw RenderError("cannot write " + path + ": " + errnoText(errno));

    // Encoding is most of a snapshot's cost (two thirds of a 25-per-second
    // series of the default scene went into zlib and libpng's filters):
    // libpng's fast mode, and RGB without the alpha channel when every pixel
    // is opaque (every figure is), a quarter less data to filter and deflate.
    bool opaque = true;
    for (std::size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
    std::vector<std::uint8_t> rgb;
    if (opaque) {
        rgb.resize(image.rgba.size() / 4 * 3);
        const std::uint8_t* from = image.rgba.data();
        std::uint8_t* to = rgb.data();
        for (std::size_t i = 0, n = image.rgba.size() / 4; i < n; ++i, from += 4, to += 3) {
            to[0] = from[0];
            to[1] = from[1];
            to[2] = from[2];
        }
    }
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = opaque ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA;
    png.flags = PNG_IMAGE_FLAG_FAST;
    const bool encoded =
        png_image_write_to_stdio(&png, file, 0, opaque ? rgb.data() : image.rgba.data(), 0, nullptr) != 0;
    const std::string pngMessage = png.message;
    png_image_free(&png);
    // Flush errors (a full disk) surface at fflush/fclose, not at fwrite.
    const int flushError = std::fflush(file) != 0 ? errno : 0;
    const int closeError = std::fclose(file) != 0 ? errno : 0;
    if (!encoded || flushError != 0 || closeError != 0) {
        std::remove(temporary.c_str());
        const std::string reason = !encoded ? pngMessage : errnoText(flushError != 0 ? flushError : closeError);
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
