#include "ColorBar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hopperlab::render {

ColorBar::ColorBar(Canvas& canvas, double valueMin, double valueMax, std::string title, int fontSize,
                   double barHeight, bool clippedTop)
    : valueMin_(valueMin), valueMax_(valueMax), title_(std::move(title)), fontSize_(fontSize),
      barHeight_(barHeight), barWidth_(std::round(0.9 * fontSize)), tickLength_(std::round(0.3 * fontSize)),
      gap_(std::round(0.3 * fontSize)), clippedTop_(clippedTop) {
    // Labels want about 2.5 line heights between them to read as separate.
    const int maxTicks = std::max(2, static_cast<int>(barHeight / (2.5 * fontSize)) + 1);
    const TickSet ticks = niceTicks(valueMin_, valueMax_, maxTicks);
    for (double value : ticks.values) {
        values_.push_back(value);
        labels_.push_back(formatTick(value, ticks));
    }
    if (clippedTop_) {
        // The top end gets its own tick "≥ max"; a round tick too close
        // below it would collide with that label.
        const double perValue = barHeight / (valueMax_ - valueMin_);
        while (!values_.empty() && (valueMax_ - values_.back()) * perValue < 1.5 * fontSize) {
            values_.pop_back();
            labels_.pop_back();
        }
        char top[32];
        std::snprintf(top, sizeof top, "%g", valueMax_);
        values_.push_back(valueMax_);
        labels_.push_back("≥ " + std::string(top));
    }
    for (const std::string& label : labels_)
        labelWidth_ = std::max<double>(labelWidth_, canvas.measure(label, fontSize).width);
    const TextRun titleRun = canvas.measure(title_, fontSize);
    width_ = barWidth_ + tickLength_ + gap_ + labelWidth_ + 2 * gap_ + titleRun.ascender + titleRun.descender;
}

void ColorBar::draw(Canvas& canvas, const ColorMap& map, Point topLeft) const {
    const double left = std::round(topLeft.x), top = std::round(topLeft.y);
    const double right = left + barWidth_, bottom = std::round(top + barHeight_);
    // One cell per pixel row pair is finer than the eye can tell apart, and
    // each cell interpolates between its end colours, so the bar is smooth.
    const int cells = 128;
    const auto colorAt = [&](double t) {
        const auto rgb = map.at(t);
        return Rgba{rgb[0], rgb[1], rgb[2], 255};
    };
    for (int i = 0; i < cells; ++i) {
        const double t0 = static_cast<double>(i) / cells, t1 = static_cast<double>(i + 1) / cells;
        canvas.fillGradientRect({left, bottom - t1 * (bottom - top), right, bottom - t0 * (bottom - top)},
                                colorAt(t1), colorAt(t0));
    }
    const double frame = std::max(1.0, std::round(fontSize_ / 16.0));
    if (clippedTop_) {
        // An equilateral triangle on the bar's top edge in the top colour,
        // outlined like the bar (Canvas::marker: half side 1.2 r, centroid
        // at the point given).
        const double halfSide = 0.5 * barWidth_ + frame;
        const double r = halfSide / 1.2, height = std::sqrt(3.0) * halfSide;
        const Point centroid{0.5 * (left + right), top - height / 3.0};
        canvas.marker(MarkerShape::Triangle, centroid, r, false, 0.0, kInk);
        const double inner = r - 2.0 * frame / 1.2;
        canvas.marker(MarkerShape::Triangle, {centroid.x, centroid.y + frame}, inner, false, 0.0, colorAt(1.0));
    } else {
        canvas.fillRect({left - frame, top - frame, right + frame, top}, kInk);
    }
    canvas.fillRect({left - frame, bottom, right + frame, bottom + frame}, kInk);
    canvas.fillRect({left - frame, top, left, bottom}, kInk);
    canvas.fillRect({right, top, right + frame, bottom}, kInk);

    for (size_t i = 0; i < values_.size(); ++i) {
        const double y = bottom - (values_[i] - valueMin_) / (valueMax_ - valueMin_) * (bottom - top);
        const double row = std::round(y - 0.5 * frame);
        canvas.fillRect({right, row, right + frame + tickLength_, row + frame}, kInk);
        canvas.text(labels_[i], fontSize_, {right + frame + tickLength_ + gap_, row + 0.5 * frame}, HAlign::Left,
                    VAlign::Middle, kInk);
    }
    const double titleX = right + frame + tickLength_ + gap_ + labelWidth_ + 2 * gap_;
    canvas.text(title_, fontSize_, {titleX, 0.5 * (top + bottom)}, HAlign::Center, VAlign::Top, kInk,
                TextDirection::Up);
}

}  // namespace hopperlab::render
