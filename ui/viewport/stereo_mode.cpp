#include "stereo_mode.h"

#include <array>
#include <utility>

namespace ui {

namespace {
const std::array<std::pair<StereoMode, const char*>, 5> kNames{{
    {StereoMode::Mono, "mono"},
    {StereoMode::SideBySide, "side-by-side"},
    {StereoMode::CrossEyed, "cross-eyed"},
    {StereoMode::Anaglyph, "anaglyph"},
    {StereoMode::QuadBuffer, "quad-buffer"},
}};
}  // namespace

QString stereoModeName(StereoMode mode)
{
    for (const auto& [m, n] : kNames)
        if (m == mode) return QString::fromLatin1(n);
    return {};
}

std::optional<StereoMode> stereoModeFromName(const QString& name)
{
    for (const auto& [m, n] : kNames)
        if (name == QLatin1String(n)) return m;
    return std::nullopt;
}

}  // namespace ui
