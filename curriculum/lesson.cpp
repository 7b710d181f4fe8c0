#include "lesson.h"

#include "json_reader.h"
#include "shipped_data.h"

#include <QCryptographicHash>
#include <QFile>

namespace curriculum {

namespace {
constexpr int kLessonFormatVersion = 1;
}

Lesson parseLesson(const QString& file, const QByteArray& bytes)
{
    const JsonReader root = JsonReader::fromBytes(file, bytes);
    root.formatVersion(kLessonFormatVersion);
    Lesson l;
    l.source = file;
    l.id = root.string(QStringLiteral("id"));
    if (l.id.isEmpty()) root.fail(QStringLiteral("id"), QStringLiteral("must not be empty"));
    l.version = root.integer(QStringLiteral("version"), std::nullopt, 1);
    l.title = root.string(QStringLiteral("title"));
    l.description = root.string(QStringLiteral("description"), QString());
    l.sceneName = root.string(QStringLiteral("scene"));
    l.contentHash = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
    return l;
}

Lesson loadLesson(const QString& idOrPath)
{
    const QString path = resolveShipped(QStringLiteral("lessons"), idOrPath);
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw LoadError(idOrPath, {}, QStringLiteral("no built-in lesson of that id and no readable file (%1)").arg(f.errorString()));
    return parseLesson(path, f.readAll());
}

QStringList builtInLessonIds() { return shippedNames(QStringLiteral("lessons")); }

}  // namespace curriculum
