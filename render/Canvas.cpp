#include "Canvas.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "GLContext.h"
#include "GlyphAtlas.h"

namespace hopperlab::render {

namespace {
// A quad extends this far beyond its shape so the anti-aliased fringe
// (coverage falls from 1 to 0 over one pixel) is not cut off.
constexpr double kFringe = 1.0;
}  // namespace

Canvas::Canvas(GLContext& gl, ShapeShader& shader, GlyphAtlas& atlas, Font& font, int width, int height)
    : gl_(gl), shader_(shader), atlas_(atlas), font_(font), width_(width), height_(height) {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    vertices_.reserve(1 << 16);
}

void Canvas::pushVertex(double x, double y, Rgba color, double localX, double localY, float sizeA, float sizeB,
                        float ring, ShapeKind kind) {
    vertices_.push_back({static_cast<float>(x), static_cast<float>(y), {color.r, color.g, color.b, color.a},
                         static_cast<float>(localX), static_cast<float>(localY), sizeA, sizeB, ring,
                         static_cast<float>(kind)});
}

// A quad centred on `centre`, its local x along the unit vector `axis` and
// local y perpendicular to it, pointing up on screen for axis (1, 0).
void Canvas::shape(Point centre, Point axis, double halfU, double halfV, float sizeA, float sizeB, float ring,
                   ShapeKind kind, Rgba color) {
    const Point up{axis.y, -axis.x};
    const auto corner = [&](double su, double sv) {
        pushVertex(centre.x + axis.x * su * halfU + up.x * sv * halfV,
                   centre.y + axis.y * su * halfU + up.y * sv * halfV, color, su * halfU, sv * halfV, sizeA,
                   sizeB, ring, kind);
    };
    corner(-1, -1); corner(1, -1); corner(1, 1);
    corner(-1, -1); corner(1, 1); corner(-1, 1);
}

void Canvas::fillRect(const Rect& rect, Rgba color) { fillGradientRect(rect, color, color); }

void Canvas::fillGradientRect(const Rect& rect, Rgba top, Rgba bottom) {
    const auto flat = [&](double x, double y, Rgba c) { pushVertex(x, y, c, 0, 0, 0, 0, -1, ShapeKind::Flat); };
    flat(rect.left, rect.top, top); flat(rect.right, rect.top, top); flat(rect.right, rect.bottom, bottom);
    flat(rect.left, rect.top, top); flat(rect.right, rect.bottom, bottom); flat(rect.left, rect.bottom, bottom);
}

void Canvas::line(Point from, Point to, double width, Rgba color, Cap cap) {
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double length = std::hypot(dx, dy);
    const Point axis = length > 0.0 ? Point{dx / length, dy / length} : Point{1.0, 0.0};
    const Point centre{0.5 * (from.x + to.x), 0.5 * (from.y + to.y)};
    const double halfLength = 0.5 * length, halfWidth = 0.5 * width;
    if (cap == Cap::Round) {
        shape(centre, axis, halfLength + halfWidth + kFringe, halfWidth + kFringe, static_cast<float>(halfLength),
              static_cast<float>(halfWidth), -1.0f, ShapeKind::Capsule, color);
    } else {
        shape(centre, axis, halfLength + kFringe, halfWidth + kFringe, static_cast<float>(halfLength),
              static_cast<float>(halfWidth), -1.0f, ShapeKind::Box, color);
    }
}

void Canvas::polyline(const std::vector<Point>& points, double width, Rgba color) {
    for (size_t i = 1; i < points.size(); ++i) line(points[i - 1], points[i], width, color, Cap::Round);
}

void Canvas::dashedPolyline(const std::vector<Point>& points, double width, Rgba color,
                            const std::vector<double>& pattern) {
    if (pattern.empty()) return polyline(points, width, color);
    size_t dash = 0;
    double left = pattern[0];  // of the current dash or gap
    for (size_t i = 1; i < points.size(); ++i) {
        const Point a = points[i - 1], b = points[i];
        const double length = std::hypot(b.x - a.x, b.y - a.y);
        double done = 0.0;
        while (done < length) {
            const double step = std::min(left, length - done);
            if (dash % 2 == 0) {
                const double t0 = done / length, t1 = (done + step) / length;
                line({a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0},
                     {a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1}, width, color, Cap::Butt);
            }
            done += step;
            left -= step;
            if (left <= 1e-9) {
                dash = (dash + 1) % pattern.size();
                left = pattern[dash];
            }
        }
    }
}

void Canvas::disc(Point centre, double radius, Rgba color) {
    shape(centre, {1.0, 0.0}, radius + kFringe, radius + kFringe, 0.0f, static_cast<float>(radius), -1.0f,
          ShapeKind::Capsule, color);
}

void Canvas::ring(Point centre, double radius, double strokeWidth, Rgba color) {
    const double extent = radius + 0.5 * strokeWidth + kFringe;
    shape(centre, {1.0, 0.0}, extent, extent, 0.0f, static_cast<float>(radius),
          static_cast<float>(0.5 * strokeWidth), ShapeKind::Capsule, color);
}

void Canvas::marker(MarkerShape markerShape, Point centre, double radius, bool open, double strokeWidth,
                    Rgba color) {
    // An open marker's stroke is centred on the outline; shrink the outline
    // by half a stroke so open and filled markers have the same outer size.
    const float ring = open ? static_cast<float>(0.5 * strokeWidth) : -1.0f;
    const double shrink = open ? 0.5 * strokeWidth : 0.0;
    const double pad = kFringe + (open ? strokeWidth : 0.0);
    constexpr double kDiagonal = 0.70710678118654752;
    switch (markerShape) {
    case MarkerShape::Circle: {
        const double r = radius - shrink;
        shape(centre, {1, 0}, r + pad, r + pad, 0.0f, static_cast<float>(r), ring, ShapeKind::Capsule, color);
        break;
    }
    case MarkerShape::Square: {
        const double h = 0.88 * radius - shrink;
        shape(centre, {1, 0}, h + pad, h + pad, static_cast<float>(h), static_cast<float>(h), ring, ShapeKind::Box,
              color);
        break;
    }
    case MarkerShape::Diamond: {
        const double h = 0.9 * radius - shrink;
        shape(centre, {kDiagonal, kDiagonal}, h + pad, h + pad, static_cast<float>(h), static_cast<float>(h), ring,
              ShapeKind::Box, color);
        break;
    }
    case MarkerShape::Triangle:
    case MarkerShape::InvertedTriangle:
    case MarkerShape::RightTriangle:
    case MarkerShape::LeftTriangle: {
        // Half side 1.2 r: the centroid sits at the marker's point and the
        // triangle reads as large as the circle of radius r.
        const double h = 1.2 * radius - 1.7320508 * shrink;
        const Point axis = markerShape == MarkerShape::Triangle         ? Point{1, 0}
                         : markerShape == MarkerShape::InvertedTriangle ? Point{-1, 0}
                         : markerShape == MarkerShape::RightTriangle    ? Point{0, 1}
                                                                        : Point{0, -1};
        shape(centre, axis, h + pad, 1.2 * h + pad, static_cast<float>(h), 0.0f, ring, ShapeKind::Triangle, color);
        break;
    }
    }
}

TextRun Canvas::measure(std::string_view text, int pixelSize) { return font_.layout(text, pixelSize); }

int Canvas::lineHeight(int pixelSize) { return font_.lineHeight(pixelSize); }

void Canvas::text(std::string_view text, int pixelSize, Point anchor, HAlign hAlign, VAlign vAlign, Rgba color,
                  TextDirection direction) {
    const TextRun run = font_.layout(text, pixelSize);
    // Work in the text's own frame (u along the text, v down across it),
    // in whole pixels, then map to the canvas.
    const int startU = hAlign == HAlign::Left ? 0
                     : hAlign == HAlign::Center ? -static_cast<int>(std::lround(0.5 * run.width))
                                                : -run.width;
    const int baselineV = vAlign == VAlign::Top      ? run.ascender
                        : vAlign == VAlign::Middle   ? static_cast<int>(std::lround(0.5 * run.capHeight))
                        : vAlign == VAlign::Baseline ? 0
                                                     : -run.descender;
    const double originX = std::round(anchor.x), originY = std::round(anchor.y);
    const auto toCanvas = [&](double u, double v) {
        return direction == TextDirection::Horizontal ? Point{originX + u, originY + v}
                                                      : Point{originX + v, originY - u};
    };
    for (const PlacedGlyph& placed : run.glyphs) {
        const Glyph& glyph = *placed.glyph;
        if (glyph.width == 0 || glyph.height == 0) continue;
        std::optional<AtlasSlot> slot = atlas_.place(glyph);
        if (!slot) {
            flush();
            atlas_.reset();
            slot = atlas_.place(glyph);
        }
        const double u0 = startU + placed.penX + glyph.left, v0 = baselineV + placed.drop - glyph.top;
        const double u1 = u0 + glyph.width, v1 = v0 + glyph.height;
        const auto corner = [&](double u, double v, float s, float t) {
            const Point p = toCanvas(u, v);
            pushVertex(p.x, p.y, color, s, t, 0, 0, -1, ShapeKind::Glyph);
        };
        corner(u0, v0, slot->s0, slot->t0); corner(u1, v0, slot->s1, slot->t0); corner(u1, v1, slot->s1, slot->t1);
        corner(u0, v0, slot->s0, slot->t0); corner(u1, v1, slot->s1, slot->t1); corner(u0, v1, slot->s0, slot->t1);
    }
}

void Canvas::setClip(const Rect& rect) {
    flush();
    const int left = static_cast<int>(std::floor(rect.left)), right = static_cast<int>(std::ceil(rect.right));
    const int top = static_cast<int>(std::floor(rect.top)), bottom = static_cast<int>(std::ceil(rect.bottom));
    glEnable(GL_SCISSOR_TEST);
    // GL counts rows from the bottom of the buffer.
    glScissor(left, height_ - bottom, std::max(0, right - left), std::max(0, bottom - top));
}

void Canvas::clearClip() {
    flush();
    glDisable(GL_SCISSOR_TEST);
}

void Canvas::flush() {
    shader_.draw(vertices_, width_, height_, atlas_.texture());
    vertices_.clear();
}

Image Canvas::finish() {
    flush();
    glDisable(GL_SCISSOR_TEST);
    return gl_.readBack();
}

}  // namespace hopperlab::render
