// Lockstep and threaded stage execution give bit-identical results.
#include <simcore/runtime/double_buffered.h>
#include <simcore/runtime/stage_runner.h>

#include <QtTest>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>

#include <sys/wait.h>
#include <unistd.h>

using namespace simcore;

namespace {

// Three stages coupled in a cycle through each other's previous outputs, with
// non-linear, non-commutative floating-point updates: any change in what a
// stage reads (order, or a value of the current step) changes the bits.
struct Coupled final : Stage {
    Coupled(int id, int work) : id_(id), work_(work) {}
    std::string_view name() const override { return "coupled"; }
    void attach(const StepPhase& phase) override { out_.attach(&phase); }
    void step(const StepContext& ctx) override
    {
        std::vector<double>& o = out_.current();
        const std::vector<double>& mine = out_.previous();
        const std::vector<double>& other = peer_->out_.previous();
        o.resize(mine.size());
        const double jaw = ctx.instruments[0].jaw;
        for (std::size_t i = 0; i < mine.size(); ++i) {
            double v = mine[i];
            for (int k = 0; k < work_; ++k) v = std::sin(v * 1.0001 + other[(i + k) % other.size()] * 0.37 + id_ * 0.01 + jaw);
            o[i] = v + 1e-3 * static_cast<double>(ctx.step % 17);
        }
    }
    void flip() override { out_.flip(); }
    void reset() override { out_.reset(std::vector<double>(64, 0.1 * id_)); }
    std::uint64_t stateHash() const override
    {
        const auto& v = out_.latest();
        return hashBytes(v.data(), v.size() * sizeof(double));
    }
    int id_, work_;
    Coupled* peer_ = nullptr;
    DoubleBuffered<std::vector<double>> out_;
};

struct Result {
    std::uint64_t hash = 0;
    std::vector<std::uint64_t> perStep;
    std::size_t threads = 0;
};

Result runCoupled(StageMode mode, int stages, std::uint64_t steps, int work)
{
    std::vector<std::unique_ptr<Coupled>> s;
    for (int i = 0; i < stages; ++i) s.push_back(std::make_unique<Coupled>(i, work));
    for (int i = 0; i < stages; ++i) s[static_cast<std::size_t>(i)]->peer_ = s[static_cast<std::size_t>((i + 1) % stages)].get();
    StageRunner runner(mode);
    for (auto& st : s) runner.add(*st);
    runner.reset();
    Result r;
    StepContext ctx;
    ctx.instruments[0].jaw = 0.5;
    runner.run(ctx, [&](StepContext& c) {
        r.perStep.push_back(runner.stateHash());
        if (c.step + 1 >= steps) return false;
        ++c.step;
        c.instruments[0].jaw = 0.5 + 0.4 * std::sin(0.01 * static_cast<double>(c.step));
        return true;
    });
    r.hash = runner.stateHash();
    r.threads = runner.threadsStarted();
    return r;
}

struct Thrower final : Stage {
    std::string_view name() const override { return "thrower"; }
    void step(const StepContext& ctx) override
    {
        if (ctx.step == 5) throw std::runtime_error("stage failed");
    }
    void flip() override {}
    void reset() override {}
};

}  // namespace

class TstStageRunner : public QObject {
    Q_OBJECT
private slots:
    void lockstepAndThreadedAreBitIdentical_data();
    void lockstepAndThreadedAreBitIdentical();
    void orderMattersOnlyThroughPreviousOutputs();
    void onlyAddedStagesRun();
    void stageExceptionEndsTheRun();
    void contractViolationsAbortInDebug();
};

void TstStageRunner::lockstepAndThreadedAreBitIdentical_data()
{
    QTest::addColumn<int>("stages");
    QTest::addColumn<int>("work");
    QTest::newRow("2 stages, light") << 2 << 1;
    QTest::newRow("3 stages, uneven cost") << 3 << 20;
}

void TstStageRunner::lockstepAndThreadedAreBitIdentical()
{
    QFETCH(int, stages);
    QFETCH(int, work);
    const Result a = runCoupled(StageMode::Lockstep, stages, 2000, work);
    const Result b = runCoupled(StageMode::Threaded, stages, 2000, work);
    QCOMPARE(a.threads, std::size_t(0));
    QCOMPARE(b.threads, std::size_t(stages));
    QCOMPARE(a.perStep.size(), std::size_t(2000));
    QCOMPARE(b.perStep, a.perStep);
    QCOMPARE(b.hash, a.hash);
    // And the state is not trivially constant.
    QVERIFY(a.perStep[10] != a.perStep[11]);
}

void TstStageRunner::orderMattersOnlyThroughPreviousOutputs()
{
    // The same stages added in the opposite order give the same result: a
    // stage never sees another stage's output of the same step.
    auto run = [](bool reversed) {
        Coupled a(0, 3), b(1, 3);
        a.peer_ = &b;
        b.peer_ = &a;
        StageRunner r(StageMode::Lockstep);
        if (reversed) {
            r.add(b);
            r.add(a);
        } else {
            r.add(a);
            r.add(b);
        }
        r.reset();
        StepContext ctx;
        r.run(ctx, [](StepContext& c) { return ++c.step < 500; });
        return a.stateHash() * 31 + b.stateHash();
    };
    QCOMPARE(run(true), run(false));
}

void TstStageRunner::onlyAddedStagesRun()
{
    StageRunner r(StageMode::Threaded);
    StepContext ctx;
    int boundaries = 0;
    r.run(ctx, [&](StepContext& c) { ++boundaries; return ++c.step < 10; });
    QCOMPARE(boundaries, 10);
    QCOMPARE(r.threadsStarted(), std::size_t(0));
    Coupled one(0, 1), two(1, 1);
    one.peer_ = &two;
    two.peer_ = &one;
    r.add(one);  // a scene with one kind of object starts one stage thread
    r.reset();
    two.reset();
    ctx = {};
    r.run(ctx, [&](StepContext& c) { return ++c.step < 10; });
    QCOMPARE(r.threadsStarted(), std::size_t(1));
}

void TstStageRunner::stageExceptionEndsTheRun()
{
    for (StageMode mode : {StageMode::Lockstep, StageMode::Threaded}) {
        Thrower t;
        Coupled c(0, 1);
        c.peer_ = &c;
        StageRunner r(mode);
        r.add(c);
        r.add(t);
        r.reset();
        StepContext ctx;
        int steps = 0;
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, r.run(ctx, [&](StepContext& s) {
            ++steps;
            ++s.step;
            return true;
        }));
        QCOMPARE(steps, 5);
    }
}

namespace {
// Runs f in a child process; true when the child died of SIGABRT.
template <class F>
bool aborts(F f)
{
    const pid_t pid = fork();
    if (pid == 0) {
        std::fclose(stderr);  // the contract message is expected; keep the log clean
        f();
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT;
}
}  // namespace

void TstStageRunner::contractViolationsAbortInDebug()
{
#if defined(NDEBUG)
    QSKIP("the threading contract is checked in builds with assertions only");
#elif defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
    QSKIP("fork in a sanitized multi-threaded process");
#else
    StepPhase phase;
    DoubleBuffered<int> out(&phase, 0);
    // Writing a stage output outside a step, flipping or reading from outside during one.
    QVERIFY(aborts([&] { out.current() = 1; }));
    phase.beginStep();
    QVERIFY(aborts([&] { out.flip(); }));
    QVERIFY(aborts([&] { (void)out.latest(); }));
    QVERIFY(!aborts([&] { out.current() = 2; (void)out.previous(); }));
    phase.endStep();
    QVERIFY(!aborts([&] { out.flip(); (void)out.latest(); }));
#endif
}

QTEST_GUILESS_MAIN(TstStageRunner)
#include "tst_stage_runner.moc"
