#pragma once
// Recordings: for every step the samples it consumed, plus the identity of what
// was run. One binary format (little-endian, format_version 1, layout in
// docs/runtime.md), written incrementally through a ChunkSink so the same bytes
// go to a file or, in chunks, to the database.
#include <simcore/tracker/tracker_sample.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace simcore {

constexpr std::uint32_t kRecordingFormatVersion = 2;  // 2 added the jitter seed; 1 still reads

struct RecordingHeader {
    std::string programVersion;    // simcore::version() of the recording program
    std::string sceneName;         // scene name or file
    std::string sceneContentHash;  // hex SHA-256 of the scene file's bytes
    std::string lessonId;          // empty when a scene was run directly
    std::string lessonVersion;
    std::string lessonContentHash;
    double dt_s = 1e-3;            // step length, s
    std::uint32_t threads = 1;     // informative: results do not depend on it
    bool jittered = false;         // format 2: the scene's vessels were moved by jitterScene(jitterSeed)
    std::uint64_t jitterSeed = 0;
};

struct StepSamples {
    std::uint64_t step = 0;               // step index (0-based)
    std::vector<TrackerSample> samples;   // in consumption order
};

struct Recording {
    RecordingHeader header;
    std::vector<StepSamples> steps;       // only steps that consumed samples, increasing
    bool finished = false;                // the end record was read
    std::uint64_t totalSteps = 0;         // from the end record
    std::string finalStateHash;           // from the end record (hex), may be empty
};

// Receives the recording's bytes in order. A file, a buffer, or db/'s chunk store.
class ChunkSink {
public:
    virtual ~ChunkSink() = default;
    virtual void write(std::span<const std::byte> bytes) = 0;
    virtual void flush() {}
};

class MemorySink final : public ChunkSink {
public:
    void write(std::span<const std::byte> bytes) override { data.insert(data.end(), bytes.begin(), bytes.end()); }
    std::vector<std::byte> data;
};

class FileSink final : public ChunkSink {
public:
    explicit FileSink(const std::string& path);  // throws std::runtime_error when it cannot be opened
    ~FileSink() override;
    FileSink(const FileSink&) = delete;
    FileSink& operator=(const FileSink&) = delete;
    void write(std::span<const std::byte> bytes) override;
    void flush() override;

private:
    std::FILE* f_ = nullptr;
};

class RecordingWriter {
public:
    // Writes the header at once; steps are buffered and handed to the sink in
    // chunks of about chunkBytes (and at flush()/finish()).
    RecordingWriter(ChunkSink& sink, const RecordingHeader& header, std::size_t chunkBytes = 64 * 1024);
    ~RecordingWriter();
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    void writeStep(std::uint64_t step, std::span<const TrackerSample> samples);  // no-op for empty steps
    void flush();
    void finish(std::uint64_t totalSteps, const std::string& finalStateHash);
    bool finished() const { return finished_; }

private:
    void emitChunkIfFull();
    ChunkSink& sink_;
    std::vector<std::byte> buf_;
    std::size_t chunkBytes_;
    std::uint64_t lastStep_ = 0;
    bool anyStep_ = false;
    bool finished_ = false;
};

// Throws std::runtime_error naming the byte offset and reason on bad input.
// A recording without its end record (a crash) reads back up to its last
// complete step record, with finished = false.
Recording readRecording(std::span<const std::byte> bytes);
Recording readRecordingFile(const std::string& path);

}  // namespace simcore
