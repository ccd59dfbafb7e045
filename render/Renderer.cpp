#include "Renderer.h"

#include "Assets.h"

namespace hopperlab::render {

Canvas Renderer::beginImage(int width, int height) {
    if (!font_) font_ = std::make_unique<Font>(assetPath("fonts/DejaVuSans.ttf"));
    gl_.begin(width, height);
    if (!shader_) shader_ = std::make_unique<ShapeShader>();
    if (!atlas_) atlas_ = std::make_unique<GlyphAtlas>();
    return Canvas(gl_, *shader_, *atlas_, *font_, width, height);
}

const ColorMap& Renderer::colorMap(const std::string& name) {
    if (auto found = colorMaps_.find(name); found != colorMaps_.end()) return found->second;
    return colorMaps_.emplace(name, ColorMap::load(name)).first->second;
}

std::string Renderer::rendererInfo() {
    beginImage(1, 1);
    return gl_.rendererInfo();
}

}  // namespace hopperlab::render
