#include <simcore/runtime/instrument_input.h>

#include <simcore/definition_error.h>

namespace simcore {

std::string_view eventTypeName(RuntimeEvent::Type t)
{
    switch (t) {
    case RuntimeEvent::Type::TrackerDropout: return "tracker_dropout";
    case RuntimeEvent::Type::TrackerRecovered: return "tracker_recovered";
    case RuntimeEvent::Type::Lag: return "lag";
    }
    return "unknown";
}

InstrumentInput::InstrumentInput(const InstrumentInputDef& def) : def_(def)
{
    if (!(def_.dropoutTimeout_s > 0)) throw DefinitionError("InstrumentInputDef.dropoutTimeout_s", "must be positive");
    if (def_.interpolationDelay_s < 0) throw DefinitionError("InstrumentInputDef.interpolationDelay_s", "must not be negative");
    reset();
}

void InstrumentInput::reset()
{
    for (int i = 0; i < kInstrumentCount; ++i) {
        states_[static_cast<std::size_t>(i)] = InstrumentState{};
        states_[static_cast<std::size_t>(i)].instrument = static_cast<Instrument>(i);
        history_[static_cast<std::size_t>(i)].clear();
        droppedOut_[static_cast<std::size_t>(i)] = false;
    }
}

void InstrumentInput::consume(double t, std::span<const TrackerSample> samples, std::vector<RuntimeEvent>& events)
{
    std::array<bool, kInstrumentCount> gotValid{false, false}, gotInvalid{false, false};
    for (const TrackerSample& s : samples) {
        const auto k = static_cast<std::size_t>(s.instrument);
        InstrumentState& st = states_[k];
        st.present = true;
        st.lastSample_s = std::max(st.lastSample_s, s.time_s);
        if (!s.valid) {
            gotInvalid[k] = true;
            gotValid[k] = false;
            history_[k].clear();
            continue;
        }
        gotValid[k] = true;
        gotInvalid[k] = false;
        auto& h = history_[k];
        // Late samples (a live source's sample stamped before one already
        // consumed) are placed in time order; equal stamps keep arrival order.
        auto it = h.end();
        while (it != h.begin() && std::prev(it)->time_s > s.time_s) --it;
        h.insert(it, s);
    }
    for (int i = 0; i < kInstrumentCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        InstrumentState& st = states_[k];
        auto& h = history_[k];
        const bool wasValid = st.valid;
        if (gotInvalid[k]) st.valid = false;
        if (gotValid[k] && !h.empty()) {
            // Evaluate the stream at t - delay: interpolate between the samples
            // around it, or take the newest when it is later than all.
            const double te = t - def_.interpolationDelay_s;
            const TrackerSample* a = nullptr;
            const TrackerSample* b = nullptr;
            for (const TrackerSample& s : h) {
                if (s.time_s <= te) a = &s;
                else if (!b) b = &s;
            }
            TrackerSample v = !a ? h.front() : (!b || b->time_s <= a->time_s) ? *a : interpolate(*a, *b, (te - a->time_s) / (b->time_s - a->time_s));
            st.pose = v.pose;
            st.jaw = v.jaw;
            st.valid = true;
            // Keep what interpolation can still need: the last sample at or before te, and later ones.
            while (h.size() > 1 && h[1].time_s <= te) h.pop_front();
        }
        if (st.valid && st.present && t - st.lastSample_s > def_.dropoutTimeout_s) st.valid = false;
        if (wasValid && !st.valid) {
            events.push_back({t, RuntimeEvent::Type::TrackerDropout, st.instrument, 0.0});
            droppedOut_[k] = true;
        }
        // First appearance is not a recovery; a return after a dropout is.
        if (!wasValid && st.valid && droppedOut_[k]) {
            events.push_back({t, RuntimeEvent::Type::TrackerRecovered, st.instrument, 0.0});
            droppedOut_[k] = false;
        }
    }
}

}  // namespace simcore
