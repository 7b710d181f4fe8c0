#include "lesson.h"

#include "json_reader.h"
#include "shipped_data.h"

#include <QCryptographicHash>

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
    const ShippedFile f = readShipped(QStringLiteral("lessons"), idOrPath, QStringLiteral("lesson"));
    return parseLesson(f.path, f.bytes);
}

QStringList builtInLessonIds() { return shippedNames(QStringLiteral("lessons")); }

}  // namespace curriculum
