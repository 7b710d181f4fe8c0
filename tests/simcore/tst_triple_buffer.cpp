// The display mailbox: a producer and a consumer thread, neither waiting.
#include <simcore/runtime/triple_buffer.h>

#include <QtTest>

#include <array>
#include <atomic>
#include <thread>

using namespace simcore;

namespace {
// A value whose parts must always be seen together: a torn read shows as a
// mismatch between the id and the payload.
struct Frame {
    std::uint64_t id = 0;
    std::array<std::uint64_t, 64> payload{};
};
}  // namespace

class TstTripleBuffer : public QObject {
    Q_OBJECT
private slots:
    void singleThreadSemantics();
    void producerAndConsumerNeverTearOrGoBack();
};

void TstTripleBuffer::singleThreadSemantics()
{
    TripleBuffer<int> b(0);
    QVERIFY(!b.acquire());  // nothing published yet
    QCOMPARE(b.front(), 0);
    b.back() = 1;
    b.publish();
    b.back() = 2;
    b.publish();  // overwrites 1: only the newest counts
    QVERIFY(b.acquire());
    QCOMPARE(b.front(), 2);
    QVERIFY(!b.acquire());  // no newer value
    QCOMPARE(b.front(), 2);
    b.back() = 3;
    b.publish();
    QVERIFY(b.acquire());
    QCOMPARE(b.front(), 3);
}

void TstTripleBuffer::producerAndConsumerNeverTearOrGoBack()
{
    TripleBuffer<Frame> b;
    constexpr std::uint64_t kFrames = 200000;
    std::atomic<bool> done{false};
    std::uint64_t seen = 0, lastId = 0, torn = 0, backwards = 0;
    std::thread consumer([&] {
        for (;;) {
            const bool finished = done.load(std::memory_order_acquire);
            if (!b.acquire()) {
                if (finished) break;  // everything published before done was seen
                continue;
            }
            const Frame& f = b.front();
            for (std::uint64_t v : f.payload)
                if (v != f.id * 7 + 1) ++torn;
            if (f.id <= lastId) ++backwards;
            lastId = f.id;
            ++seen;
        }
    });
    for (std::uint64_t i = 1; i <= kFrames; ++i) {
        Frame& f = b.back();
        f.id = i;
        f.payload.fill(i * 7 + 1);
        b.publish();
    }
    done.store(true, std::memory_order_release);
    consumer.join();
    QCOMPARE(torn, std::uint64_t(0));
    QCOMPARE(backwards, std::uint64_t(0));
    QVERIFY(seen > 0);
    // The consumer ends with the newest frame.
    QCOMPARE(lastId, kFrames);
}

QTEST_GUILESS_MAIN(TstTripleBuffer)
#include "tst_triple_buffer.moc"
