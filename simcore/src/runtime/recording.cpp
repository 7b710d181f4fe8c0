#include <simcore/runtime/recording.h>

#include <bit>
#include <cstring>
#include <stdexcept>

namespace simcore {

static_assert(std::endian::native == std::endian::little, "the recording writer assumes a little-endian host");

namespace {

constexpr char kMagic[8] = {'M', 'S', 'I', 'M', 'R', 'E', 'C', '\0'};
constexpr std::uint8_t kStepTag = 'S';
constexpr std::uint8_t kEndTag = 'E';
constexpr std::size_t kSampleBytes = 8 + 1 + 1 + 3 * 8 + 4 * 8 + 8;

template <class T>
void put(std::vector<std::byte>& b, T v)
{
    const auto* p = reinterpret_cast<const std::byte*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
}

void putString(std::vector<std::byte>& b, const std::string& s)
{
    put<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    b.insert(b.end(), p, p + s.size());
}

class Reader {
public:
    explicit Reader(std::span<const std::byte> b) : b_(b) {}
    bool atEnd() const { return pos_ == b_.size(); }
    std::size_t pos() const { return pos_; }
    bool has(std::size_t n) const { return b_.size() - pos_ >= n; }
    template <class T>
    T get()
    {
        need(sizeof(T), "truncated");
        T v;
        std::memcpy(&v, b_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string getString()
    {
        const auto n = get<std::uint32_t>();
        if (n > (1u << 20)) fail("string longer than 1 MiB");
        need(n, "truncated string");
        std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    void need(std::size_t n, const char* why) const
    {
        if (!has(n)) fail(why);
    }
    [[noreturn]] void fail(const std::string& why) const
    {
        throw std::runtime_error("recording: byte " + std::to_string(pos_) + ": " + why);
    }

private:
    std::span<const std::byte> b_;
    std::size_t pos_ = 0;
};

}  // namespace

FileSink::FileSink(const std::string& path) : f_(std::fopen(path.c_str(), "wb"))
{
    if (!f_) throw std::runtime_error("cannot open recording file for writing: " + path);
}

FileSink::~FileSink()
{
    if (f_) std::fclose(f_);
}

void FileSink::write(std::span<const std::byte> bytes)
{
    if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size()) throw std::runtime_error("recording: write failed");
}

void FileSink::flush() { std::fflush(f_); }

RecordingWriter::RecordingWriter(ChunkSink& sink, const RecordingHeader& h, std::size_t chunkBytes)
    : sink_(sink), chunkBytes_(chunkBytes == 0 ? 1 : chunkBytes)
{
    const auto* m = reinterpret_cast<const std::byte*>(kMagic);
    buf_.insert(buf_.end(), m, m + sizeof kMagic);
    put<std::uint32_t>(buf_, kRecordingFormatVersion);
    putString(buf_, h.programVersion);
    putString(buf_, h.sceneName);
    putString(buf_, h.sceneContentHash);
    putString(buf_, h.lessonId);
    putString(buf_, h.lessonVersion);
    putString(buf_, h.lessonContentHash);
    put<double>(buf_, h.dt_s);
    put<std::uint32_t>(buf_, h.threads);
    put<std::uint8_t>(buf_, h.jittered ? 1 : 0);
    put<std::uint64_t>(buf_, h.jitterSeed);
    flush();  // the identity is on disk before the first step
}

RecordingWriter::~RecordingWriter()
{
    try {
        flush();
    } catch (...) {  // a destructor must not throw; finish() reports errors
    }
}

void RecordingWriter::writeStep(std::uint64_t step, std::span<const TrackerSample> samples)
{
    if (samples.empty()) return;
    if (finished_) throw std::logic_error("RecordingWriter: step written after finish()");
    if (anyStep_ && step <= lastStep_) throw std::logic_error("RecordingWriter: steps must increase");
    anyStep_ = true;
    lastStep_ = step;
    buf_.reserve(buf_.size() + 13 + samples.size() * kSampleBytes);
    put<std::uint8_t>(buf_, kStepTag);
    put<std::uint64_t>(buf_, step);
    put<std::uint32_t>(buf_, static_cast<std::uint32_t>(samples.size()));
    for (const TrackerSample& s : samples) {
        put<double>(buf_, s.time_s);
        put<std::uint8_t>(buf_, static_cast<std::uint8_t>(s.instrument));
        put<std::uint8_t>(buf_, s.valid ? 1 : 0);
        for (int i = 0; i < 3; ++i) put<double>(buf_, s.pose.position_mm[i]);
        put<double>(buf_, s.pose.orientation.w());
        put<double>(buf_, s.pose.orientation.x());
        put<double>(buf_, s.pose.orientation.y());
        put<double>(buf_, s.pose.orientation.z());
        put<double>(buf_, s.jaw);
    }
    emitChunkIfFull();
}

void RecordingWriter::emitChunkIfFull()
{
    if (buf_.size() >= chunkBytes_) flush();
}

void RecordingWriter::flush()
{
    if (!buf_.empty()) {
        sink_.write(buf_);
        buf_.clear();
    }
    sink_.flush();
}

void RecordingWriter::finish(std::uint64_t totalSteps, const std::string& finalStateHash)
{
    if (finished_) return;
    put<std::uint8_t>(buf_, kEndTag);
    put<std::uint64_t>(buf_, totalSteps);
    putString(buf_, finalStateHash);
    finished_ = true;
    flush();
}

Recording readRecording(std::span<const std::byte> bytes)
{
    Reader r(bytes);
    Recording rec;
    r.need(sizeof kMagic, "too short for a recording");
    for (char c : kMagic)
        if (r.get<char>() != c) r.fail("not a MicroSim recording (bad magic)");
    const auto version = r.get<std::uint32_t>();
    if (version == 0 || version > kRecordingFormatVersion)
        r.fail("format_version " + std::to_string(version) + " is not supported (newest: " + std::to_string(kRecordingFormatVersion) + ")");
    RecordingHeader& h = rec.header;
    h.programVersion = r.getString();
    h.sceneName = r.getString();
    h.sceneContentHash = r.getString();
    h.lessonId = r.getString();
    h.lessonVersion = r.getString();
    h.lessonContentHash = r.getString();
    h.dt_s = r.get<double>();
    h.threads = r.get<std::uint32_t>();
    if (version >= 2) {
        h.jittered = r.get<std::uint8_t>() != 0;
        h.jitterSeed = r.get<std::uint64_t>();
    }
    if (!(h.dt_s > 0)) r.fail("dt_s must be positive");
    while (!r.atEnd()) {
        const std::size_t recordStart = r.pos();
        const auto tag = r.get<std::uint8_t>();
        if (tag == kStepTag) {
            // A record cut short by a crash ends the readable part.
            if (!r.has(12)) break;
            StepSamples st;
            st.step = r.get<std::uint64_t>();
            const auto n = r.get<std::uint32_t>();
            if (!r.has(static_cast<std::size_t>(n) * kSampleBytes)) break;
            if (!rec.steps.empty() && st.step <= rec.steps.back().step) r.fail("step indices must increase");
            st.samples.resize(n);
            for (TrackerSample& s : st.samples) {
                s.time_s = r.get<double>();
                const auto ins = r.get<std::uint8_t>();
                if (ins >= kInstrumentCount) r.fail("instrument index out of range");
                s.instrument = static_cast<Instrument>(ins);
                s.valid = r.get<std::uint8_t>() != 0;
                for (int i = 0; i < 3; ++i) s.pose.position_mm[i] = r.get<double>();
                const double w = r.get<double>(), x = r.get<double>(), y = r.get<double>(), z = r.get<double>();
                s.pose.orientation = Quat(w, x, y, z);
                s.jaw = r.get<double>();
            }
            rec.steps.push_back(std::move(st));
        } else if (tag == kEndTag) {
            rec.totalSteps = r.get<std::uint64_t>();
            rec.finalStateHash = r.getString();
            rec.finished = true;
            if (!r.atEnd()) r.fail("bytes after the end record");
        } else {
            (void)recordStart;
            r.fail("unknown record tag " + std::to_string(tag));
        }
    }
    return rec;
}

Recording readRecordingFile(const std::string& path)
{
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw std::runtime_error("cannot open recording: " + path);
    std::vector<std::byte> data;
    std::byte buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.insert(data.end(), buf, buf + n);
    std::fclose(f);
    return readRecording(data);
}

}  // namespace simcore
