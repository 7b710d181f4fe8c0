#pragma once
// Latest-value mailbox between one producer (the simulation) and one consumer
// (the display): neither side ever waits for the other. Three slots: the
// producer owns one, the consumer owns one, the third is the hand-over slot.
// publish() swaps the producer's slot with the hand-over slot and marks it
// fresh; acquire() swaps the consumer's slot with the hand-over slot when it is
// fresh. One atomic exchange per operation; wait-free.
#include <atomic>
#include <cstdint>

namespace simcore {

template <class T>
class TripleBuffer {
public:
    TripleBuffer() = default;
    explicit TripleBuffer(const T& initial) : slots_{initial, initial, initial} {}
    TripleBuffer(const TripleBuffer&) = delete;
    TripleBuffer& operator=(const TripleBuffer&) = delete;

    // Producer side: write into back(), then publish().
    T& back() { return slots_[back_]; }
    void publish()
    {
        const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
        back_ = old & kIndex;
    }

    // Consumer side: acquire() returns true when a newer value than the one
    // held was taken; front() is the consumer's value either way.
    bool acquire()
    {
        if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
        const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
        front_ = old & kIndex;
        return true;
    }
    const T& front() const { return slots_[front_]; }
    T& front() { return slots_[front_]; }

private:
    static constexpr std::uint8_t kFresh = 0x4;
    static constexpr std::uint8_t kIndex = 0x3;
    T slots_[3]{};
    std::uint8_t back_ = 0;                // producer's slot (producer thread only)
    std::atomic<std::uint8_t> middle_{1};  // hand-over slot index | fresh bit
    std::uint8_t front_ = 2;               // consumer's slot (consumer thread only)
};

}  // namespace simcore
