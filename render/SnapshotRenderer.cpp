#include "SnapshotRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ColorBar.h"
#include "RenderError.h"
#include "Ticks.h"

namespace hopperlab::render {

namespace {

void validate(const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style) {
    if (frames.empty()) throw RenderError("snapshot: no scene to draw");
    if (style.width < 64 || style.height < 64) {
        throw RenderError("snapshot: image size " + std::to_string(style.width) + "x" +
                          std::to_string(style.height) + " is below 64x64");
    }
    for (size_t i = 0; i < frames.size(); ++i) {
        const SnapshotFrame& frame = frames[i];
        const std::string which = frames.size() > 1 ? "snapshot scene " + std::to_string(i) + ": " : "snapshot: ";
        if (!(frame.boxWidth > 0.0 && frame.boxHeight > 0.0 && std::isfinite(frame.boxWidth) &&
              std::isfinite(frame.boxHeight))) {
            throw RenderError(which + "box must have a positive, finite width and height");
        }
        if (const auto& b = frame.band) {
            if (!(std::isfinite(b->left) && std::isfinite(b->right) && std::isfinite(b->bottom) &&
                  std::isfinite(b->top) && b->left < b->right && b->bottom < b->top)) {
                throw RenderError(which + "band must be a finite rectangle with left < right and bottom < top");
            }
        }
        const size_t n = frame.x.size();
        if (frame.y.size() != n || frame.radius.size() != n || frame.speed.size() != n) {
            throw RenderError(which + "x, y, radius and speed must have one entry per particle (sizes " +
                              std::to_string(frame.x.size()) + ", " + std::to_string(frame.y.size()) + ", " +
                              std::to_string(frame.radius.size()) + ", " + std::to_string(frame.speed.size()) +
                              ")");
        }
    }
}

// The colour scale: the style's, or 0 to a round number above the fastest particle.
std::pair<double, double> speedRange(const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style) {
    if (style.speedMax > style.speedMin && std::isfinite(style.speedMin) && std::isfinite(style.speedMax)) {
        return {style.speedMin, style.speedMax};
    }
    double fastest = 0.0;
    for (const SnapshotFrame& frame : frames) {
        for (double speed : frame.speed) {
            if (std::isfinite(speed)) fastest = std::max(fastest, speed);
        }
    }
    return {0.0, fastest > 0.0 ? niceCeil(fastest) : 1.0};
}

// One decimal (t = 20.0 s), or as many as the time needs up to three, so
// the frames of a film at 25 per second (every 0.04 s) each show their own.
// A frame's time is a whole number of steps (t = 20 may be 19.999994 s),
// so a time "needs" a decimal when it lies more than 0.1 ms from its
// rounding: more than a step's rounding (a step is about 1e-5 s), less
// than any spacing of frames one would ask for.
std::string timeLabel(double time) {
    int decimals = 1;
    auto rounded = [&](int d) { return std::round(time * std::pow(10.0, d)) / std::pow(10.0, d); };
    while (decimals < 3 && std::fabs(time - rounded(decimals)) > 1e-4) ++decimals;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "t = %.*f s", decimals, time);
    return buffer;
}

Rgba rgba(const std::array<std::uint8_t, 3>& rgb) { return {rgb[0], rgb[1], rgb[2], 255}; }

// Whether a disc is faster than the top of the colour scale (drawn in the top colour).
bool anyFaster(const std::vector<SnapshotFrame>& frames, double speedMax) {
    for (const SnapshotFrame& frame : frames)
        for (double speed : frame.speed)
            if (std::isfinite(speed) && speed > speedMax * (1.0 + 1e-9)) return true;
    return false;
}

// The neck band stands out from viridis (purple to yellow) in vermillion.
constexpr Rgba kBandColor{213, 94, 0, 255};

// A round length (1, 2 or 5 x 10^k m) near a fifth of the box width.
double scaleBarMetres(double boxWidth) {
    const double target = 0.2 * boxWidth;
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * decade <= target) return m * decade;
    return decade;
}

// A bar of `metres` with end ticks and its length above it, left end at
// `left`, the bar's centre line at `middle`; no wider than the bar, so it
// fits under the colour bar.
void drawScaleBar(Canvas& canvas, double left, double middle, double metres, double pixelsPerMetre, int fontSize) {
    const double length = std::round(metres * pixelsPerMetre);
    const double thick = std::max(2.0, std::round(fontSize / 10.0));
    const double tick = std::round(0.35 * fontSize);
    const double x0 = std::round(left), y = std::round(middle);
    canvas.fillRect({x0, y - 0.5 * thick, x0 + length, y + 0.5 * thick}, kInk);
    canvas.fillRect({x0, y - tick, x0 + thick, y + tick}, kInk);
    canvas.fillRect({x0 + length - thick, y - tick, x0 + length, y + tick}, kInk);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", metres);
    canvas.text(label, fontSize, {x0 + 0.5 * length, y - tick - 0.2 * fontSize}, HAlign::Center, VAlign::Bottom,
                kInk);
}

void drawScene(Canvas& canvas, const SnapshotFrame& frame, const SceneRect& scene, const ColorMap& map,
               double speedMin, double speedMax, int fontSize) {
    const double s = scene.pixelsPerMetre;
    const auto toPixels = [&](double x, double y) {
        return Point{scene.left + x * s, scene.top + (frame.boxHeight - y) * s};
    };
    const Rect box{scene.left, scene.top, scene.left + frame.boxWidth * s, scene.top + frame.boxHeight * s};

    // The periodic top and bottom edges are not walls; a thin grey frame
    // marks the domain without suggesting one.
    canvas.fillRect({box.left - 1, box.top - 1, box.right + 1, box.top}, kLightGrey);
    canvas.fillRect({box.left - 1, box.bottom, box.right + 1, box.bottom + 1}, kLightGrey);
    canvas.fillRect({box.left - 1, box.top, box.left, box.bottom}, kLightGrey);
    canvas.fillRect({box.right, box.top, box.right + 1, box.bottom}, kLightGrey);

    canvas.setClip(box);
    for (size_t i = 0; i < frame.x.size(); ++i) {
        if (!std::isfinite(frame.x[i]) || !std::isfinite(frame.y[i]) || !(frame.radius[i] > 0.0)) continue;
        const double t = (frame.speed[i] - speedMin) / (speedMax - speedMin);
        canvas.disc(toPixels(frame.x[i], frame.y[i]), frame.radius[i] * s, rgba(map.at(t)));
    }
    for (const Disc& obstacle : frame.obstacles) {
        const Point centre = toPixels(obstacle.x, obstacle.y);
        canvas.disc(centre, obstacle.radius * s, kDarkGrey);
        canvas.disc(centre, obstacle.radius * s - 1.5, kMidGrey);
    }
    // Walls keep their full thickness where they run along the side edges
    // but stop at the periodic edges, where the box continues.
    const double wallWidth = std::max({3.0, 0.1 * s, 2.0 * frame.wallRadius * s});
    canvas.setClip({box.left - wallWidth, box.top, box.right + wallWidth, box.bottom});
    for (const Segment& wall : frame.walls) {
        canvas.line(toPixels(wall.x0, wall.y0), toPixels(wall.x1, wall.y1), wallWidth, kInk, Cap::Round);
    }
    canvas.clearClip();
    // The measuring band: its outline (the stroke's inner edge on the band's
    // edge, so the discs inside stay visible) and "band" to its right.
    if (const auto& band = frame.band) {
        const double stroke = std::max(1.5, std::round(fontSize / 12.0));
        const Point a = toPixels(band->left, band->top), b = toPixels(band->right, band->bottom);
        const Rect r{a.x - stroke, a.y - stroke, b.x + stroke, b.y + stroke};
        canvas.fillRect({r.left, r.top, r.right, a.y}, kBandColor);
        canvas.fillRect({r.left, b.y, r.right, r.bottom}, kBandColor);
        canvas.fillRect({r.left, a.y, a.x, b.y}, kBandColor);
        canvas.fillRect({b.x, a.y, r.right, b.y}, kBandColor);
        const double labelSize = std::max(10, static_cast<int>(std::lround(0.85 * fontSize)));
        canvas.text("band", static_cast<int>(labelSize), {r.right + 0.4 * labelSize + wallWidth, 0.5 * (a.y + b.y)},
                    HAlign::Left, VAlign::Middle, kBandColor);
    }
}

}  // namespace

Image renderScenes(Renderer& renderer, const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style,
                   SnapshotLayout* layout) {
    validate(frames, style);
    const ColorMap& map = renderer.colorMap(style.colorMap);
    const auto [speedMin, speedMax] = speedRange(frames, style);
    Canvas canvas = renderer.beginImage(style.width, style.height);

    // Type scales with the image height: 24 px at 1200 rows.
    const int fontSize = std::max(11, static_cast<int>(std::lround(0.02 * style.height)));
    const int captionSize = static_cast<int>(std::lround(1.1 * fontSize));
    const double margin = std::round(0.025 * std::min(style.width, style.height));
    const bool anyCaption = std::any_of(frames.begin(), frames.end(), [](const auto& f) { return !f.caption.empty(); });
    const bool sameTime = std::all_of(frames.begin(), frames.end(), [&](const auto& f) { return f.time == frames[0].time; });
    // Captions sit on their descender line, so a subscript lifts its caption:
    // the band above the scenes holds the lowest-reaching one.
    int captionDescent = 0;
    for (const SnapshotFrame& frame : frames)
        captionDescent = std::max(captionDescent, canvas.measure(frame.caption, captionSize).extraDescent());
    const double captionBand = anyCaption ? canvas.lineHeight(captionSize) + captionDescent + 0.4 * fontSize : 0.0;
    const double timeBand = canvas.lineHeight(fontSize) + 0.4 * fontSize;
    const double sceneGap = std::round(1.5 * fontSize);
    const double barGap = std::round(1.5 * fontSize);

    const double availableHeight = style.height - 2 * margin - captionBand - timeBand;
    double totalBoxWidth = 0.0, tallest = 0.0;
    for (const SnapshotFrame& frame : frames) {
        totalBoxWidth += frame.boxWidth;
        tallest = std::max(tallest, frame.boxHeight);
    }
    // The bar's width depends on its labels, which depend on its height:
    // size the bar for the height-limited scale, then check the width.
    double scale = availableHeight / tallest;
    const bool clipped = anyFaster(frames, speedMax);
    const ColorBar probe(canvas, speedMin, speedMax, "speed (m/s)", fontSize, 0.6 * tallest * scale, clipped);
    const double fixedWidth = 2 * margin + (frames.size() - 1) * sceneGap + barGap + probe.width();
    scale = std::min(scale, (style.width - fixedWidth) / totalBoxWidth);
    if (!(scale > 0.0)) throw RenderError("snapshot: image too narrow for the scenes and the colour bar");
    const ColorBar colorBar(canvas, speedMin, speedMax, "speed (m/s)", fontSize, 0.6 * tallest * scale, clipped);

    const double groupWidth = totalBoxWidth * scale + (frames.size() - 1) * sceneGap + barGap + colorBar.width();
    const double sceneTop = std::round(margin + captionBand + 0.5 * (availableHeight - tallest * scale));
    double left = std::round(0.5 * (style.width - groupWidth));
    SnapshotLayout placed;
    for (const SnapshotFrame& frame : frames) {
        // Shorter boxes share the tallest one's bottom edge.
        const SceneRect scene{left, sceneTop + (tallest - frame.boxHeight) * scale, scale};
        drawScene(canvas, frame, scene, map, speedMin, speedMax, fontSize);
        const double centreX = left + 0.5 * frame.boxWidth * scale;
        if (!frame.caption.empty()) {
            canvas.text(frame.caption, captionSize, {centreX, scene.top - 0.4 * fontSize}, HAlign::Center,
                        VAlign::Bottom, kInk);
        }
        if (!sameTime) {
            canvas.text(timeLabel(frame.time), fontSize, {centreX, sceneTop + tallest * scale + 0.4 * fontSize},
                        HAlign::Center, VAlign::Top, kInk);
        }
        placed.scenes.push_back(scene);
        left += frame.boxWidth * scale + sceneGap;
    }
    const double scenesRight = left - sceneGap;
    if (sameTime) {
        const double centreX = 0.5 * (std::round(0.5 * (style.width - groupWidth)) + scenesRight);
        canvas.text(timeLabel(frames[0].time), fontSize, {centreX, sceneTop + tallest * scale + 0.4 * fontSize},
                    HAlign::Center, VAlign::Top, kInk);
    }
    const Point barAt{scenesRight + barGap, sceneTop + 0.2 * tallest * scale};
    colorBar.draw(canvas, map, barAt);
    // One scale bar for every scene (they share the scale), under the colour bar.
    drawScaleBar(canvas, barAt.x, barAt.y + 0.6 * tallest * scale + 3.5 * fontSize,
                 scaleBarMetres(frames.front().boxWidth), scale, fontSize);
    if (layout != nullptr) *layout = std::move(placed);
    return canvas.finish();
}

}  // namespace hopperlab::render
