#include "NeighborList.h"

#include <algorithm>
#include <cmath>

#include "SpatialOrder.h"

namespace hopperlab {

namespace {

double maxRadius(const Particles& p) {
    double r = 0.0;
    for (double ri : p.radius) r = std::max(r, ri);
    return r;
}

bool withinReach(const Particles& p, int i, int j, double periodY, double extra) {
    const double dx = p.x[i] - p.x[j];
    const double dy = minimumImage(p.y[i] - p.y[j], periodY);
    const double reach = p.radius[i] + p.radius[j] + extra;
    return dx * dx + dy * dy < reach * reach;
}

// Copies xi of every (key) present in both the old and the new sorted lists.
template <class OldKey, class NewKey>
void carrySprings(const std::vector<double>& oldXi, const OldKey& oldKey, int oldCount,
                  std::vector<double>& newXi, const NewKey& newKey, int newCount) {
    int o = 0;
    for (int k = 0; k < newCount; ++k) {
        const auto key = newKey(k);
        while (o < oldCount && oldKey(o) < key) ++o;
        newXi[k] = (o < oldCount && oldKey(o) == key) ? oldXi[o] : 0.0;
    }
}

// Sorts keys first * n + second (first < second < n) in O(P): a counting
// sort by `first`, then each disc's few partners (about three in a dense
// heap) by insertion. std::sort's P log P was 45% of a rebuild at 2185 discs
// (measured with perf), the only part of a step that grew faster than N.
void sortPairKeys(std::vector<std::uint64_t>& keys, int n) {
    const std::uint64_t un = std::uint64_t(n);
    std::vector<int> start(n + 1, 0);
    for (std::uint64_t key : keys) ++start[key / un + 1];
    for (int i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<std::uint64_t> sorted(keys.size());
    {
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::uint64_t key : keys) sorted[fill[key / un]++] = key;
    }
    for (int i = 0; i < n; ++i)
        for (int a = start[i] + 1; a < start[i + 1]; ++a)
            for (int b = a; b > start[i] && sorted[b - 1] > sorted[b]; --b) std::swap(sorted[b - 1], sorted[b]);
    keys.swap(sorted);
}

}  // namespace

NeighborList::NeighborList(double boxWidth, double periodY, double skin)
    : boxWidth_(boxWidth), periodY_(periodY), skin_(skin) {}

double NeighborList::cellSize(const Particles& p) const { return 2.0 * maxRadius(p) + skin_; }

namespace {

// Feature lists are kept in (particle, shift, feature) order.
std::uint64_t featureKey(const FeatureContacts& l, int k) {
    const int s = l.shiftY[k] == 0.0 ? 0 : (l.shiftY[k] > 0.0 ? 1 : 2);
    return (std::uint64_t(l.particle[k]) * 3 + s) * 1024 + std::uint64_t(l.feature[k]);
}

// Puts entries [0, count) in the order of key(k), applying the same order to
// every column through `move(from, to)`.
template <class Key, class Reorder>
void sortEntries(int count, Key key, Reorder reorder) {
    std::vector<std::pair<std::uint64_t, int>> keyed(count);
    for (int k = 0; k < count; ++k) keyed[k] = {key(k), k};
    std::sort(keyed.begin(), keyed.end());
    std::vector<int> order(count);
    for (int k = 0; k < count; ++k) order[k] = keyed[k].second;
    reorder(order);
}

template <class T>
void reorderColumn(std::vector<T>& column, const std::vector<int>& order) {
    if (!column.empty()) applyOrder(column, order);  // frictionless lists keep no xi
}

}  // namespace

void NeighborList::renumber(const std::vector<int>& newIndex) {
    const std::uint64_t n = newIndex.size();
    for (int k = 0; k < pairs.size(); ++k) {
        int i = newIndex[pairs.first[k]], j = newIndex[pairs.second[k]];
        if (i > j) std::swap(i, j);
        pairs.first[k] = i;
        pairs.second[k] = j;
    }
    sortEntries(
        pairs.size(), [&](int k) { return std::uint64_t(pairs.first[k]) * n + std::uint64_t(pairs.second[k]); },
        [&](const std::vector<int>& order) {
            reorderColumn(pairs.first, order);
            reorderColumn(pairs.second, order);
            reorderColumn(pairs.xi, order);
        });
    for (FeatureContacts* list : {&segments, &corners, &obstacle}) {
        for (int& i : list->particle) i = newIndex[i];
        sortEntries(
            list->size(), [&](int k) { return featureKey(*list, k); },
            [&](const std::vector<int>& order) {
                reorderColumn(list->particle, order);
                reorderColumn(list->feature, order);
                reorderColumn(list->shiftY, order);
                reorderColumn(list->xi, order);
            });
    }
    xAtBuild_.clear();  // forces the rebuild that must follow
    yAtBuild_.clear();
}

bool NeighborList::needsRebuild(const Particles& p) const {
    const int n = p.size();
    if (int(xAtBuild_.size()) != n) return true;
    const double limit2 = 0.25 * skin_ * skin_;
    for (int i = 0; i < n; ++i) {
        const double dx = p.x[i] - xAtBuild_[i];
        const double dy = minimumImage(p.y[i] - yAtBuild_[i], periodY_);
        if (dx * dx + dy * dy > limit2) return true;
    }
    return false;
}

void NeighborList::buildPairs(const Particles& p, std::vector<std::uint64_t>& keys) {
    const int n = p.size();
    keys.clear();
    auto push = [&](int i, int j) {
        if (i > j) std::swap(i, j);
        keys.push_back(std::uint64_t(i) * std::uint64_t(n) + std::uint64_t(j));
    };
    cells_.bin(p, boxWidth_, periodY_, cellSize(p));
    const int nx = cells_.nx, ny = cells_.ny;
    if (ny < 3) {  // too few rows for a periodic stencil to see each pair once
        keys = bruteForcePairs(p, periodY_, skin_);
        return;
    }
    const std::vector<int>& start = cells_.start;
    const std::vector<int>& members = cells_.members;
    // Half stencil: the cell itself, its right neighbour and the three above.
    static const int stencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int cy = 0; cy < ny; ++cy) {
        for (int cx = 0; cx < nx; ++cx) {
            const int c = cy * nx + cx;
            for (int a = start[c]; a < start[c + 1]; ++a) {
                const int i = members[a];
                for (int b = a + 1; b < start[c + 1]; ++b)
                    if (withinReach(p, i, members[b], periodY_, skin_)) push(i, members[b]);
                for (const auto& s : stencil) {
                    const int ox = cx + s[0];
                    if (ox < 0 || ox >= nx) continue;
                    const int oy = (cy + s[1]) % ny;
                    const int o = oy * nx + ox;
                    for (int b = start[o]; b < start[o + 1]; ++b)
                        if (withinReach(p, i, members[b], periodY_, skin_)) push(i, members[b]);
                }
            }
        }
    }
    sortPairKeys(keys, n);
}

void NeighborList::buildFeatures(const Particles& p, const Boundary& boundary) {
    segments.clear();
    corners.clear();
    obstacle.clear();
    const int n = p.size();
    // The y-range every feature lies in: a y-image of a disc farther than
    // its reach from that range touches nothing, which rules out the two
    // shifted images of all but the discs near y = 0 and y = Ly.
    double lowest = INFINITY, highest = -INFINITY;
    auto cover = [&](double y0, double y1) {
        lowest = std::min(lowest, y0);
        highest = std::max(highest, y1);
    };
    for (const WallSegment& w : boundary.segments)
        cover(std::min(w.a.y, w.b.y) - w.radius, std::max(w.a.y, w.b.y) + w.radius);
    for (const WallCorner& c : boundary.corners) cover(c.point.y - c.radius, c.point.y + c.radius);
    if (boundary.obstacle)
        cover(boundary.obstacle->centre.y - boundary.obstacle->radius,
              boundary.obstacle->centre.y + boundary.obstacle->radius);
    const double shifts[3] = {0.0, periodY_, -periodY_};
    for (int i = 0; i < n; ++i) {
        const double reach = p.radius[i] + skin_;
        for (double shift : shifts) {
            const Vec2 c{p.x[i], p.y[i] + shift};
            if (c.y + reach < lowest || c.y - reach > highest) continue;
            auto add = [&](FeatureContacts& list, int f) {
                list.particle.push_back(i);
                list.feature.push_back(f);
                list.shiftY.push_back(shift);
            };
            for (int f = 0; f < int(boundary.segments.size()); ++f)
                if (norm(c - projectOnSegment(c, boundary.segments[f]).closest) <
                    reach + boundary.segments[f].radius)
                    add(segments, f);
            for (int f = 0; f < int(boundary.corners.size()); ++f)
                if (norm(c - boundary.corners[f].point) < reach + boundary.corners[f].radius) add(corners, f);
            if (boundary.obstacle &&
                norm(c - boundary.obstacle->centre) < reach + boundary.obstacle->radius)
                add(obstacle, 0);
        }
    }
}

void NeighborList::rebuild(const Particles& p, const Boundary& boundary, bool keepHistory) {
    const int n = p.size();
    ++rebuilds_;
    std::vector<std::uint64_t> keys;
    buildPairs(p, keys);

    PairContacts next;
    next.first.resize(keys.size());
    next.second.resize(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
        next.first[k] = int(keys[k] / std::uint64_t(n));
        next.second[k] = int(keys[k] % std::uint64_t(n));
    }
    if (keepHistory) {
        next.xi.resize(keys.size());
        auto oldKey = [&](int k) {
            return std::uint64_t(pairs.first[k]) * std::uint64_t(n) + std::uint64_t(pairs.second[k]);
        };
        auto newKey = [&](int k) { return keys[k]; };
        carrySprings(pairs.xi, oldKey, int(pairs.xi.size()), next.xi, newKey, next.size());
    }
    pairs = std::move(next);

    FeatureContacts oldSegments = std::move(segments), oldCorners = std::move(corners),
                    oldObstacle = std::move(obstacle);
    buildFeatures(p, boundary);
    if (keepHistory) {
        auto carry = [&](const FeatureContacts& old, FeatureContacts& now) {
            now.xi.assign(now.size(), 0.0);
            auto oldKey = [&](int k) { return featureKey(old, k); };
            auto newKey = [&](int k) { return featureKey(now, k); };
            carrySprings(old.xi, oldKey, int(old.xi.size()), now.xi, newKey, now.size());
        };
        carry(oldSegments, segments);
        carry(oldCorners, corners);
        carry(oldObstacle, obstacle);
    }
    xAtBuild_ = p.x;
    yAtBuild_ = p.y;
}

std::vector<std::uint64_t> bruteForcePairs(const Particles& p, double periodY, double extra) {
    const int n = p.size();
    std::vector<std::uint64_t> keys;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (withinReach(p, i, j, periodY, extra))
                keys.push_back(std::uint64_t(i) * std::uint64_t(n) + std::uint64_t(j));
    return keys;
}

}  // namespace hopperlab
