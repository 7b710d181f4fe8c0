#include <simcore/tracker/scripted_source.h>

#include <chrono>

namespace simcore {

namespace {
// How far a deterministic source runs ahead of its clock, s: enough that the
// simulation never waits in steady state, small enough to bound memory.
constexpr double kLookahead_s = 0.5;
}  // namespace

ScriptedSource::ScriptedSource(ScriptDef def) : def_(std::move(def))
{
    validate(def_);
    end_ = scriptEnd_s(def_);
}

ScriptedSource::~ScriptedSource() { stop(); }

void ScriptedSource::start(SourceClock clock)
{
    clearStopped();
    thread_ = std::jthread([this, clock = std::move(clock)](std::stop_token st) {
        const SourceClock c = clock;
        std::uint64_t n = 0;
        while (!st.stop_requested()) {
            const double t = static_cast<double>(n) / def_.sampleRate_hz;
            if (t > end_) {
                advanceHorizon(std::numeric_limits<double>::infinity());
                break;
            }
            if (t > c() + kLookahead_s) {
                std::this_thread::sleep_for(std::chrono::microseconds(500));
                continue;
            }
            for (const auto& s : def_.instruments) publishSample(evaluate(s, def_.interpolation, t));
            advanceHorizon(t);
            ++n;
        }
        markStopped();
    });
}

void ScriptedSource::stop()
{
    if (thread_.joinable()) {
        thread_.request_stop();
        thread_.join();
    }
    markStopped();
}

}  // namespace simcore
