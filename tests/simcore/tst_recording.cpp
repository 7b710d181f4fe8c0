// The recording format: round trip, chunked writing, layout, truncation, errors.
#include <simcore/runtime/recording.h>

#include <QtTest>

#include <cstring>

using namespace simcore;

namespace {

struct CountingSink final : ChunkSink {
    void write(std::span<const std::byte> b) override
    {
        chunks.emplace_back(b.begin(), b.end());
        for (auto x : b) all.push_back(x);
    }
    std::vector<std::vector<std::byte>> chunks;
    std::vector<std::byte> all;
};

RecordingHeader header()
{
    RecordingHeader h;
    h.programVersion = "0.1.0";
    h.sceneName = "vessel-handling";
    h.sceneContentHash = "ab12";
    h.lessonId = "handling-basics";
    h.lessonVersion = "3";
    h.lessonContentHash = "cd34";
    h.dt_s = 1e-3;
    h.threads = 3;
    return h;
}

TrackerSample sample(int i)
{
    TrackerSample s;
    s.time_s = i * 0.01 + 1e-7;
    s.instrument = i % 3 ? Instrument::Left : Instrument::Right;
    s.pose.position_mm = Vec3(i * 0.1, -i * 0.2, 1.0 / (i + 1));
    s.pose.orientation = Quat(Eigen::AngleAxisd(i * 0.01, Vec3(1, 2, 3).normalized()));
    s.jaw = (i % 7) / 7.0;
    s.valid = i % 11 != 0;
    return s;
}

}  // namespace

class TstRecording : public QObject {
    Q_OBJECT
private slots:
    void roundTripIsBitExact();
    void chunksConcatenateToTheSameBytes();
    void layoutIsAsDocumented();
    void truncatedRecordingReadsUpToLastCompleteStep();
    void badInputIsRefused();
};

void TstRecording::roundTripIsBitExact()
{
    MemorySink sink;
    {
        RecordingWriter w(sink, header());
        for (int k = 0; k < 500; ++k) {
            std::vector<TrackerSample> s;
            if (k % 10 == 0) s = {sample(k), sample(k + 1)};
            w.writeStep(static_cast<std::uint64_t>(k), s);
        }
        w.finish(500, "00ff00ff00ff00ff");
    }
    const Recording r = readRecording(sink.data);
    QVERIFY(r.finished);
    QCOMPARE(r.totalSteps, std::uint64_t(500));
    QCOMPARE(QString::fromStdString(r.finalStateHash), QStringLiteral("00ff00ff00ff00ff"));
    QCOMPARE(QString::fromStdString(r.header.lessonId), QStringLiteral("handling-basics"));
    QCOMPARE(QString::fromStdString(r.header.sceneContentHash), QStringLiteral("ab12"));
    QCOMPARE(r.header.dt_s, 1e-3);
    QCOMPARE(r.header.threads, 3u);
    QCOMPARE(r.steps.size(), std::size_t(50));  // empty steps are not stored
    for (std::size_t i = 0; i < r.steps.size(); ++i) {
        QCOMPARE(r.steps[i].step, std::uint64_t(i * 10));
        QCOMPARE(r.steps[i].samples.size(), std::size_t(2));
        const TrackerSample e = sample(static_cast<int>(i * 10));
        const TrackerSample& g = r.steps[i].samples[0];
        QCOMPARE(g.time_s, e.time_s);
        QVERIFY(g.pose.position_mm == e.pose.position_mm);
        QVERIFY(g.pose.orientation.coeffs() == e.pose.orientation.coeffs());
        QCOMPARE(g.jaw, e.jaw);
        QCOMPARE(g.valid, e.valid);
        QCOMPARE(g.instrument, e.instrument);
    }
}

void TstRecording::chunksConcatenateToTheSameBytes()
{
    MemorySink whole;
    CountingSink chunked;
    {
        RecordingWriter a(whole, header(), 1 << 20);
        RecordingWriter b(chunked, header(), 1000);
        for (int k = 0; k < 300; ++k) {
            const std::vector<TrackerSample> s = {sample(k)};
            a.writeStep(static_cast<std::uint64_t>(k), s);
            b.writeStep(static_cast<std::uint64_t>(k), s);
        }
        a.finish(300, "");
        b.finish(300, "");
    }
    QVERIFY(chunked.chunks.size() > 10);
    for (std::size_t i = 1; i + 1 < chunked.chunks.size(); ++i) QVERIFY(chunked.chunks[i].size() >= 1000);
    QVERIFY(chunked.all == whole.data);
    QCOMPARE(readRecording(chunked.all).steps.size(), std::size_t(300));
}

void TstRecording::layoutIsAsDocumented()
{
    RecordingHeader h;  // all strings empty
    h.jittered = true;
    h.jitterSeed = 0x0123456789abcdefull;
    MemorySink sink;
    RecordingWriter w(sink, h);
    const std::vector<TrackerSample> one = {sample(1)};
    w.writeStep(7, one);
    w.finish(9, "");
    const auto& d = sink.data;
    // magic(8) version(4) 6 strings x u32 length(24) dt(8) threads(4) jittered(1) seed(8) = 57
    // step: tag(1) step(8) count(4) sample(74) = 87; end: tag(1) steps(8) hash length(4) = 13
    constexpr std::size_t H = 57;
    QCOMPARE(d.size(), std::size_t(H + 87 + 13));
    QCOMPARE(std::memcmp(d.data(), "MSIMREC\0", 8), 0);
    std::uint32_t version;
    std::memcpy(&version, d.data() + 8, 4);
    QCOMPARE(version, kRecordingFormatVersion);
    QCOMPARE(static_cast<int>(d[48]), 1);
    std::uint64_t seed;
    std::memcpy(&seed, d.data() + 49, 8);
    QCOMPARE(seed, h.jitterSeed);
    QCOMPARE(static_cast<char>(d[H]), 'S');
    std::uint64_t step;
    std::memcpy(&step, d.data() + H + 1, 8);
    QCOMPARE(step, std::uint64_t(7));
    QCOMPARE(static_cast<char>(d[H + 87]), 'E');
    const Recording back = readRecording(d);
    QVERIFY(back.header.jittered);
    QCOMPARE(back.header.jitterSeed, h.jitterSeed);

    // A format-1 file (no jitter fields) still reads, as not jittered.
    std::vector<std::byte> v1(d.begin(), d.begin() + 48);
    v1.insert(v1.end(), d.begin() + H, d.end());
    const std::uint32_t one32 = 1;
    std::memcpy(v1.data() + 8, &one32, 4);
    const Recording old = readRecording(v1);
    QVERIFY(!old.header.jittered);
    QVERIFY(old.finished);
    QCOMPARE(old.steps.size(), std::size_t(1));
    QCOMPARE(old.steps[0].step, std::uint64_t(7));
}

void TstRecording::truncatedRecordingReadsUpToLastCompleteStep()
{
    MemorySink sink;
    RecordingWriter w(sink, header());
    for (int k = 0; k < 20; ++k) {
        const std::vector<TrackerSample> s = {sample(k)};
        w.writeStep(static_cast<std::uint64_t>(k), s);
    }
    w.flush();  // a crash here: no end record
    std::vector<std::byte> cut(sink.data.begin(), sink.data.end() - 30);
    const Recording r = readRecording(cut);
    QVERIFY(!r.finished);
    QCOMPARE(r.steps.size(), std::size_t(19));
}

void TstRecording::badInputIsRefused()
{
    std::vector<std::byte> junk(64, std::byte{0x41});
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, readRecording(junk));
    MemorySink sink;
    {
        RecordingWriter w(sink, header());
        w.finish(0, "");
    }
    auto future = sink.data;
    future[8] = std::byte{99};  // format_version 99
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, readRecording(future));
    auto tag = sink.data;
    tag[tag.size() - 13] = std::byte{'X'};
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, readRecording(tag));
    MemorySink s2;
    RecordingWriter w2(s2, header());
    const std::vector<TrackerSample> one = {sample(0)};
    w2.writeStep(5, one);
    QVERIFY_THROWS_EXCEPTION(std::logic_error, w2.writeStep(5, one));
}

QTEST_GUILESS_MAIN(TstRecording)
#include "tst_recording.moc"
