#pragma once
// Plain records of an attempt: what a run hands to the data layer and what the
// dashboards and replays read back.
#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace db {

enum class AttemptState { Running, Completed, Aborted, Interrupted };
QString stateName(AttemptState s);  // "running", "completed", "aborted", "interrupted"
bool parseState(const QString& name, AttemptState* out);

struct AttemptStart {
    qint64 userId = 0;          // whose attempt it is
    // A lesson attempt names the lesson version it is scored against...
    QString lessonId;           // e.g. "handling-basics"; empty for free practice
    int lessonVersion = 0;
    QString lessonContentHash;  // SHA-256 hex of the lesson file
    QString lessonTitle;
    // ...free practice names the scene instead (a lesson attempt may name it too).
    QString sceneName;
    QString sceneHash;
    QString programVersion;     // MicroSim version string
    QString simcoreVersion;
};

struct EventRecord {
    qint64 seq = 0;     // 0, 1, 2, ... per attempt, assigned by the data layer
    double t_s = 0.0;   // simulated time since the attempt started, s
    QString type;       // "grasp", "pierce_entry", ...
    QString payload;    // JSON text
};

struct MetricRecord {
    QString name;       // e.g. "piercing_angle_error"
    double value = 0.0;
    QString unit;       // e.g. "deg", "mm", "s", "1"
};

struct RecordingChunk {
    qint64 seq = 0;     // assigned by the data layer
    double t0_s = 0.0;  // first sample time in the chunk, s
    double t1_s = 0.0;  // last sample time, s
    QString format;     // the tracker recording format name and version, e.g. "msrec/1"
    QByteArray data;
};

struct AttemptBatch {
    std::vector<EventRecord> events;
    std::vector<MetricRecord> metrics;
    std::vector<RecordingChunk> chunks;
    bool empty() const { return events.empty() && metrics.empty() && chunks.empty(); }
};

struct AttemptResult {
    AttemptState state = AttemptState::Completed;  // Completed or Aborted
    std::optional<double> score;
    std::optional<bool> passed;  // when unset and a score and threshold exist: score >= threshold
    bool valid = true;
    QStringList invalidReasons;  // why not valid
};

struct AttemptSummary {
    qint64 id = 0;
    qint64 userId = 0;
    QString userName;
    QString lessonId;            // empty for free practice
    int lessonVersion = 0;
    QString lessonContentHash;
    QString sceneName;
    QString sceneHash;
    QString programVersion;
    QString simcoreVersion;
    QString startedAt;           // ISO 8601 UTC
    QString endedAt;             // empty while running
    QString heartbeatAt;
    AttemptState state = AttemptState::Running;
    std::optional<double> score;
    std::optional<bool> passed;
    bool valid = true;
    QStringList invalidReasons;
    int eventCount = 0;
    std::optional<double> thresholdMinScore;  // the threshold the attempt was judged against
    int thresholdVersion = 0;
};

}  // namespace db
