#pragma once
#include <map>
#include <memory>
#include <string>

#include "Canvas.h"
#include "ColorMap.h"
#include "Font.h"
#include "GLContext.h"
#include "GlyphAtlas.h"
#include "ShapeShader.h"

namespace hopperlab::render {

// Everything a drawing needs, created on first use and kept for the next
// image: the GL context, its shader and glyph atlas, the font, colour maps.
// One per process (see ModuleEntry.cpp); not thread-safe by itself.
class Renderer {
public:
    // A white canvas of the given size; creates the context on the first call.
    Canvas beginImage(int width, int height);

    const ColorMap& colorMap(const std::string& name);
    std::string rendererInfo();

private:
    // Declared first so it is destroyed last: the GL objects below need it.
    GLContext gl_;
    std::unique_ptr<ShapeShader> shader_;
    std::unique_ptr<GlyphAtlas> atlas_;
    std::unique_ptr<Font> font_;
    std::map<std::string, ColorMap> colorMaps_;
};

}  // namespace hopperlab::render
