#include "PlotLegend.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

namespace hopperlab::render {

PlotLegend::PlotLegend(Canvas& canvas, std::vector<LegendEntry> entries, int fontSize, const PlotStroke& stroke)
    : entries_(std::move(entries)), fontSize_(fontSize), stroke_(stroke), padding_(std::round(0.55 * fontSize)),
      rowHeight_(std::round(1.35 * fontSize)), swatchWidth_(std::round(2.4 * fontSize)),
      gap_(std::round(0.5 * fontSize)) {
    if (entries_.empty()) return;
    // Labels are centred on their row by the capital height; a subscript
    // reaching below the font's descender would run into the next row or
    // the frame, so every row grows by twice that reach (keeping labels on
    // the row's middle).
    int extraDescent = 0;
    for (const LegendEntry& entry : entries_) {
        const TextRun run = canvas.measure(entry.label, fontSize_);
        labelWidths_.push_back(run.width);
        extraDescent = std::max(extraDescent, run.extraDescent());
    }
    rowHeight_ += 2 * extraDescent;
    setRows(entries_.size());
}

void PlotLegend::setRows(std::size_t rows) {
    rows_ = rows;
    width_ = layOut(labelWidths_, rows_, &columnLeft_);
    height_ = 2 * padding_ + rowHeight_ * rows_;
}

double PlotLegend::layOut(const std::vector<double>& labelWidths, std::size_t rows,
                          std::vector<double>* columnLeft) const {
    columnLeft->clear();
    double x = padding_;
    for (std::size_t first = 0; first < labelWidths.size(); first += rows) {
        if (first) x += 2 * gap_;  // between columns
        columnLeft->push_back(x);
        const std::size_t last = std::min(labelWidths.size(), first + rows);
        x += swatchWidth_ + gap_ + *std::max_element(labelWidths.begin() + first, labelWidths.begin() + last);
    }
    return x + padding_;
}

void PlotLegend::wrapWithin(Canvas& canvas, double maxWidth, double maxHeight) {
    if (entries_.empty() || height_ <= maxHeight) return;
    const std::size_t maxRows = std::max<std::size_t>(1, std::size_t((maxHeight - 2 * padding_) / rowHeight_));
    const std::size_t n = entries_.size();
    // The fewest columns that hold every entry, balanced (more columns
    // would only be wider).
    const std::size_t fewest = (n + maxRows - 1) / maxRows, balanced = (n + fewest - 1) / fewest;
    std::vector<double> left;
    if (layOut(labelWidths_, balanced, &left) <= maxWidth) {
        setRows(balanced);
        return;
    }
    // Too many for the space: keep the most columns that fit, fewer than
    // those, each of maxRows, and leave out the last marker entries.
    auto isPoint = [&](std::size_t i) {
        return entries_[i].swatch == SwatchKind::Marker || entries_[i].swatch == SwatchKind::MarkerOnLine;
    };
    std::vector<std::size_t> markers;
    for (std::size_t i = 0; i < n; ++i)
        if (isPoint(i)) markers.push_back(i);
    for (std::size_t columns = fewest - 1; columns >= 1; --columns) {
        const std::size_t slots = maxRows * columns;
        if (n - slots + 1 > markers.size()) continue;
        const std::size_t leaveOut = n - slots + 1;  // one slot names them
        const std::size_t from = markers[markers.size() - leaveOut];
        std::vector<LegendEntry> kept;
        std::vector<double> widths;
        LegendEntry more;
        more.swatch = SwatchKind::Line;
        more.color = withAlpha(kWhite, 0.0);
        more.label = "+ " + std::to_string(leaveOut) + " more, not listed";
        for (std::size_t i = 0; i < n; ++i) {
            if (isPoint(i) && i >= from) {
                if (i == from) kept.push_back(more), widths.push_back(canvas.measure(more.label, fontSize_).width);
                continue;
            }
            kept.push_back(entries_[i]), widths.push_back(labelWidths_[i]);
        }
        if (layOut(widths, maxRows, &left) <= maxWidth || columns == 1) {
            entries_ = std::move(kept), labelWidths_ = std::move(widths);
            setRows(maxRows);
            return;
        }
    }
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
        const std::size_t row = i % rows_, column = i / rows_;
        const double rowMiddle = std::round(box.top + padding_ + (row + 0.5) * rowHeight_);
        const double x0 = box.left + columnLeft_[column], x1 = x0 + swatchWidth_, xMid = 0.5 * (x0 + x1);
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
        case SwatchKind::DashesOverBand: {
            const double half = std::round(0.3 * fontSize_);
            canvas.fillRect({x0, rowMiddle - half, x1, rowMiddle + half}, withAlpha(entry.color, kReferenceBandAlpha));
            canvas.dashedPolyline({from, to}, stroke_.lineWidth, entry.color, entry.dashPattern);
            break;
        }
        }
        canvas.text(entry.label, fontSize_, {x1 + gap_, rowMiddle}, HAlign::Left, VAlign::Middle, kInk);
    }
}

}  // namespace hopperlab::render
