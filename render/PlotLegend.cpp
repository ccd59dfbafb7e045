#include "PlotLegend.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace hopperlab::render {

PlotLegend::PlotLegend(Canvas& canvas, std::vector<LegendEntry> entries, int fontSize, const PlotStroke& stroke)
    : entries_(std::move(entries)), fontSize_(fontSize), stroke_(stroke), padding_(std::round(0.55 * fontSize)),
      rowHeight_(std::round(1.35 * fontSize)), swatchWidth_(std::round(2.4 * fontSize)),
      gap_(std::round(0.5 * fontSize)) {
    if (entries_.empty()) return;
    double labelWidth = 0.0;
    for (const LegendEntry& entry : entries_) {
        labelWidth = std::max<double>(labelWidth, canvas.measure(entry.label, fontSize_).width);
    }
    width_ = 2 * padding_ + swatchWidth_ + gap_ + labelWidth;
    height_ = 2 * padding_ + rowHeight_ * entries_.size();
}

Point PlotLegend::bestPlacement(const Rect& area, const std::vector<Point>& occupied, int* covered) const {
    const double inset = std::round(0.6 * fontSize_);
    const double left = area.left + inset, right = area.right - inset - width_;
    const double top = area.top + inset, bottom = area.bottom - inset - height_;
    const double middleX = std::round(0.5 * (area.left + area.right - width_));
    const double middleY = std::round(0.5 * (area.top + area.bottom - height_));
    const Point candidates[] = {{right, top},    {left, top},        {right, bottom}, {left, bottom},
                                {middleX, top},  {middleX, bottom},  {right, middleY}, {left, middleY}};
    // Marks just outside the box still crowd it; keep a clear margin.
    const double margin = stroke_.markerRadius + 2.0;
    Point best = candidates[0];
    int fewest = INT_MAX;
    for (const Point& corner : candidates) {
        const Rect box{corner.x - margin, corner.y - margin, corner.x + width_ + margin, corner.y + height_ + margin};
        const int count = static_cast<int>(
            std::count_if(occupied.begin(), occupied.end(), [&](Point p) { return box.contains(p); }));
        if (count < fewest) {
            fewest = count;
            best = corner;
        }
    }
    *covered = fewest;
    return {std::round(best.x), std::round(best.y)};
}

void PlotLegend::draw(Canvas& canvas, Point topLeft) const {
    const Rect box{topLeft.x, topLeft.y, topLeft.x + width_, topLeft.y + height_};
    canvas.fillRect({box.left - 1, box.top - 1, box.right + 1, box.bottom + 1}, kLightGrey);
    canvas.fillRect(box, withAlpha(kWhite, 0.92));
    for (size_t i = 0; i < entries_.size(); ++i) {
        const LegendEntry& entry = entries_[i];
        const double rowMiddle = std::round(box.top + padding_ + (i + 0.5) * rowHeight_);
        const double x0 = box.left + padding_, x1 = x0 + swatchWidth_, xMid = 0.5 * (x0 + x1);
        const Point from{x0, rowMiddle}, to{x1, rowMiddle}, centre{xMid, rowMiddle};
        switch (entry.swatch) {
        case SwatchKind::Line:
            if (entry.dashPattern.empty()) canvas.line(from, to, stroke_.lineWidth, entry.color, Cap::Butt);
            else canvas.dashedPolyline({from, to}, stroke_.lineWidth, entry.color, entry.dashPattern);
            break;
        case SwatchKind::MarkerOnLine:
            canvas.line(from, to, stroke_.lineWidth, entry.color, Cap::Butt);
            canvas.marker(entry.marker, centre, stroke_.markerRadius, entry.openMarker, stroke_.markerStroke,
                          entry.color);
            break;
        case SwatchKind::Marker:
            canvas.marker(entry.marker, centre, stroke_.markerRadius, entry.openMarker, stroke_.markerStroke,
                          entry.color);
            break;
        case SwatchKind::Dots:
            for (double dx : {-0.3, 0.0, 0.3}) {
                canvas.disc({xMid + dx * swatchWidth_, rowMiddle}, 1.5 * stroke_.dotRadius, entry.color);
            }
            break;
        case SwatchKind::Dashes:
            canvas.dashedPolyline({from, to}, stroke_.lineWidth, entry.color, entry.dashPattern);
            break;
        }
        canvas.text(entry.label, fontSize_, {x1 + gap_, rowMiddle}, HAlign::Left, VAlign::Middle, kInk);
    }
}

}  // namespace hopperlab::render
