#include <simcore/tracker/mouse_keyboard_source.h>

#include <simcore/definition_error.h>

#include <algorithm>
#include <chrono>

namespace simcore {

MouseKeyboardSource::MouseKeyboardSource(double rate_hz)
{
    if (!(rate_hz > 0 && rate_hz <= 10000)) throw DefinitionError("MouseKeyboardSource.rate_hz", "must be in (0, 10000]");
    period_s_ = 1.0 / rate_hz;
}

MouseKeyboardSource::~MouseKeyboardSource() { stop(); }

void MouseKeyboardSource::setPose(Instrument i, const Pose& p)
{
    std::lock_guard lock(stateMutex_);
    poses_[static_cast<std::size_t>(i)] = p;
}

void MouseKeyboardSource::pushPoseDelta(Instrument i, const Vec3& translation_mm, const Quat& rotation)
{
    std::lock_guard lock(stateMutex_);
    Pose& p = poses_[static_cast<std::size_t>(i)];
    p.position_mm += translation_mm;
    p.orientation = (p.orientation * rotation).normalized();
}

void MouseKeyboardSource::setJaw(Instrument i, double opening)
{
    std::lock_guard lock(stateMutex_);
    jaws_[static_cast<std::size_t>(i)] = std::clamp(opening, 0.0, 1.0);
}

Pose MouseKeyboardSource::pose(Instrument i) const
{
    std::lock_guard lock(stateMutex_);
    return poses_[static_cast<std::size_t>(i)];
}

void MouseKeyboardSource::start(SourceClock clock)
{
    clearStopped();
    clock_ = std::move(clock);
    thread_ = std::jthread([this](std::stop_token st) { run(st); });
}

void MouseKeyboardSource::run(std::stop_token st)
{
    auto next = std::chrono::steady_clock::now();
    while (!st.stop_requested()) {
        const double t = clock_();
        std::array<Pose, kInstrumentCount> poses;
        std::array<double, kInstrumentCount> jaws;
        {
            std::lock_guard lock(stateMutex_);
            poses = poses_;
            jaws = jaws_;
        }
        for (int i = 0; i < kInstrumentCount; ++i) {
            TrackerSample s;
            s.time_s = t;
            s.instrument = static_cast<Instrument>(i);
            s.pose = poses[static_cast<std::size_t>(i)];
            s.jaw = jaws[static_cast<std::size_t>(i)];
            publishSample(s);
        }
        advanceHorizon(t);
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period_s_));
        std::this_thread::sleep_until(next);
    }
    markStopped();
}

void MouseKeyboardSource::stop()
{
    if (thread_.joinable()) {
        thread_.request_stop();
        thread_.join();
    }
    markStopped();
}

}  // namespace simcore
