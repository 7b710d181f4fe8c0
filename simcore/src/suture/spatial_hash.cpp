#include "spatial_hash.h"

#include <array>

namespace simcore::detail {

void SpatialHash::reset(double cell, std::size_t tableSize)
{
    inv_ = 1.0 / cell;
    std::size_t n = 16;
    while (n < tableSize) n <<= 1;
    mask_ = n - 1;
    head_.assign(n, -1);
    next_.clear();
    item_.clear();
    cellI_.clear();
    cellJ_.clear();
    cellK_.clear();
}

void SpatialHash::insert(std::int32_t item, const Vec3& lo, const Vec3& hi)
{
    const auto a = cellOf(lo), b = cellOf(hi);
    for (int i = a[0]; i <= b[0]; ++i)
        for (int j = a[1]; j <= b[1]; ++j)
            for (int k = a[2]; k <= b[2]; ++k) {
                const std::size_t h = hash(i, j, k);
                const auto e = std::int32_t(item_.size());
                item_.push_back(item);
                cellI_.push_back(i);
                cellJ_.push_back(j);
                cellK_.push_back(k);
                next_.push_back(head_[h]);
                head_[h] = e;
            }
}

}  // namespace simcore::detail
