#include <simcore/runtime/stage_runner.h>

#include <barrier>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace simcore {

std::uint64_t hashBytes(const void* data, std::size_t n, std::uint64_t h)
{
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::string hashHex(std::uint64_t h)
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void StageRunner::add(Stage& stage)
{
    stage.attach(phase_);
    stages_.push_back(&stage);
}

void StageRunner::reset()
{
    for (Stage* s : stages_) s->reset();
}

std::uint64_t StageRunner::stateHash() const
{
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const Stage* s : stages_) {
        const std::uint64_t sh = s->stateHash();
        h = hashBytes(&sh, sizeof sh, h);
    }
    return h;
}

void StageRunner::run(StepContext& ctx, const Boundary& boundary)
{
    threadsStarted_ = 0;
    if (mode_ == StageMode::Threaded && !stages_.empty()) runThreaded(ctx, boundary);
    else runLockstep(ctx, boundary);
}

void StageRunner::runLockstep(StepContext& ctx, const Boundary& boundary)
{
    for (;;) {
        phase_.beginStep();
        try {
            for (Stage* s : stages_) s->step(ctx);
        } catch (...) {
            phase_.endStep();
            throw;
        }
        phase_.endStep();
        for (Stage* s : stages_) s->flip();
        if (!boundary(ctx)) return;
    }
}

namespace {

struct SharedRun {
    std::mutex errorMutex;
    std::exception_ptr error;
    bool keepGoing = true;  // written by the completion only; the barrier orders it
    void fail(std::exception_ptr e)
    {
        std::lock_guard lock(errorMutex);
        if (!error) error = std::move(e);
    }
};

}  // namespace

void StageRunner::runThreaded(StepContext& ctx, const Boundary& boundary)
{
    SharedRun shared;
    // The completion runs on exactly one thread after all stages arrived and
    // before any is released: the boundary phase of threading.h.
    auto completion = [&]() noexcept {
        phase_.endStep();
        bool failed;
        {
            std::lock_guard lock(shared.errorMutex);
            failed = static_cast<bool>(shared.error);
        }
        if (failed) {
            shared.keepGoing = false;
            return;
        }
        try {
            for (Stage* s : stages_) s->flip();
            shared.keepGoing = boundary(ctx);
        } catch (...) {
            shared.fail(std::current_exception());
            shared.keepGoing = false;
        }
        if (shared.keepGoing) phase_.beginStep();
    };
    std::barrier sync(static_cast<std::ptrdiff_t>(stages_.size()), completion);
    phase_.beginStep();
    {
        std::vector<std::jthread> threads;
        threads.reserve(stages_.size());
        for (Stage* stage : stages_) {
            threads.emplace_back([&, stage] {
                for (;;) {
                    try {
                        stage->step(ctx);
                    } catch (...) {
                        shared.fail(std::current_exception());
                    }
                    sync.arrive_and_wait();
                    if (!shared.keepGoing) return;
                }
            });
            ++threadsStarted_;
        }
    }  // joined
    if (shared.error) std::rethrow_exception(shared.error);
}

}  // namespace simcore
