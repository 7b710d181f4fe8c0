#pragma once
// A small uniform spatial hash for the thread's own edges and for tissue
// triangles. Private to suture/ on purpose: it stands in for the collision
// module's bounding-sphere hierarchy and can be swapped for it.
#include <simcore/math/vec.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace simcore::detail {

class SpatialHash {
public:
    // Items are boxes; each is inserted in every cell its box touches.
    void reset(double cell, std::size_t tableSize);
    void insert(std::int32_t item, const Vec3& lo, const Vec3& hi);
    // Calls f(item) for every item in the cells the box touches (items can repeat).
    template <class F>
    void query(const Vec3& lo, const Vec3& hi, F&& f) const
    {
        const auto a = cellOf(lo), b = cellOf(hi);
        for (int i = a[0]; i <= b[0]; ++i)
            for (int j = a[1]; j <= b[1]; ++j)
                for (int k = a[2]; k <= b[2]; ++k) {
                    const std::size_t h = hash(i, j, k);
                    for (std::int32_t e = head_[h]; e >= 0; e = next_[e])
                        if (cellI_[e] == i && cellJ_[e] == j && cellK_[e] == k) f(item_[e]);
                }
    }
    std::size_t entryCount() const { return item_.size(); }

private:
    std::array<int, 3> cellOf(const Vec3& p) const
    {
        return {int(std::floor(p.x() * inv_)), int(std::floor(p.y() * inv_)), int(std::floor(p.z() * inv_))};
    }
    std::size_t hash(int i, int j, int k) const
    {
        const std::uint64_t h = std::uint64_t(std::int64_t(i)) * 73856093ull ^ std::uint64_t(std::int64_t(j)) * 19349663ull
                                ^ std::uint64_t(std::int64_t(k)) * 83492791ull;
        return std::size_t(h & mask_);
    }
    double inv_ = 1.0;
    std::uint64_t mask_ = 0;
    std::vector<std::int32_t> head_, next_, item_, cellI_, cellJ_, cellK_;
};

}  // namespace simcore::detail
