#include "attempt_store.h"

#include <curriculum/run_report.h>
#include <db/account_repository.h>
#include <db/attempt_repository.h>
#include <db/database.h>
#include <simcore/version.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <stdexcept>

namespace microsim::cli {

class AttemptStore::Chunks final : public simcore::ChunkSink {
public:
    Chunks(db::AttemptRecorder& rec, const std::atomic<double>& now) : rec_(rec), now_(now) {}
    void write(std::span<const std::byte> bytes) override
    {
        const double t = now_.load();
        rec_.addRecordingChunk(last_, t, QStringLiteral("msimrec/1"),
                               QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size())));
        last_ = t;
    }

private:
    db::AttemptRecorder& rec_;
    const std::atomic<double>& now_;
    double last_ = 0.0;
};

AttemptStore::AttemptStore(const QString& dbPath, const QString& userName, const RunTarget& target)
{
    db::AttemptStart s;
    {
        db::Database d(dbPath);
        const auto user = db::AccountRepository(d).findUser(db::User::localAdministrator(), userName);
        if (!user) throw std::runtime_error(QStringLiteral("%1: no user named '%2'").arg(dbPath, userName).toStdString());
        s.userId = user->id;
    }
    if (target.lesson) {
        s.lessonId = target.lesson->id;
        s.lessonVersion = target.lesson->version;
        s.lessonContentHash = QString::fromLatin1(target.lesson->contentHash);
        s.lessonTitle = target.lesson->title;
    }
    s.sceneName = QString::fromStdString(target.scene.def.name);
    s.sceneHash = QString::fromLatin1(target.scene.contentHash);
    s.programVersion = QStringLiteral(MICROSIM_VERSION_STRING);
    s.simcoreVersion = QString::fromLatin1(simcore::version().data(), qsizetype(simcore::version().size()));
    recorder_ = std::make_unique<db::AttemptRecorder>(dbPath, db::User::localAdministrator(), s);
    chunks_ = std::make_unique<Chunks>(*recorder_, now_s_);
}

AttemptStore::~AttemptStore() = default;

simcore::ChunkSink& AttemptStore::chunks() { return *chunks_; }

simcore::Simulation::EventSink AttemptStore::eventSink()
{
    return [this](const simcore::StepContext& ctx, std::span<const simcore::SimEvent> added) {
        now_s_.store(ctx.time_s);
        for (const simcore::SimEvent& e : added)
            recorder_->addEvent(e.t, QString::fromStdString(e.type),
                                QString::fromUtf8(QJsonDocument(curriculum::eventJson(e)).toJson(QJsonDocument::Compact)));
    };
}

void AttemptStore::finish(const RunOutcome& outcome)
{
    const QJsonObject& report = outcome.report;
    const QJsonObject metrics = report.value(QStringLiteral("metrics")).toObject();
    for (auto it = metrics.begin(); it != metrics.end(); ++it)
        if (it.value().isDouble()) recorder_->addMetric(it.key(), it.value().toDouble(), outcome.metricUnits.value(it.key()));
    db::AttemptResult r;
    r.valid = report.value(QStringLiteral("valid")).toBool();
    for (const QJsonValue& v : report.value(QStringLiteral("invalid_reasons")).toArray()) r.invalidReasons << v.toString();
    recorder_->finish(r);
}

simcore::Recording loadStoredRecording(const QString& dbPath, qint64 attemptId)
{
    db::Database d(dbPath);
    db::AttemptRepository attempts(d);
    const db::User admin = db::User::localAdministrator();
    if (!attempts.get(admin, attemptId))
        throw std::runtime_error(QStringLiteral("%1: no attempt %2").arg(dbPath).arg(attemptId).toStdString());
    std::vector<std::byte> bytes;
    for (const db::RecordingChunk& c : attempts.recordingChunks(admin, attemptId)) {
        const auto* p = reinterpret_cast<const std::byte*>(c.data.constData());
        bytes.insert(bytes.end(), p, p + c.data.size());
    }
    if (bytes.empty())
        throw std::runtime_error(QStringLiteral("%1: attempt %2 has no recording").arg(dbPath).arg(attemptId).toStdString());
    return simcore::readRecording(bytes);
}

}  // namespace microsim::cli
