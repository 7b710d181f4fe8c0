#include "json_reader.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>

#include <cmath>

namespace curriculum {

JsonReader::JsonReader(QString file, QJsonObject object, QString path)
    : file_(std::move(file)), object_(std::move(object)), path_(std::move(path))
{
}

JsonReader JsonReader::fromBytes(const QString& file, const QByteArray& bytes)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError)
        throw LoadError(file, {}, QStringLiteral("not valid JSON at offset %1: %2").arg(err.offset).arg(err.errorString()));
    if (!doc.isObject()) throw LoadError(file, {}, QStringLiteral("the document must be a JSON object"));
    return JsonReader(file, doc.object());
}

JsonReader JsonReader::fromFile(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) throw LoadError(path, {}, QStringLiteral("cannot open: %1").arg(f.errorString()));
    return fromBytes(path, f.readAll());
}

QString JsonReader::pathOf(const QString& key) const { return path_.isEmpty() ? key : path_ + '.' + key; }

void JsonReader::fail(const QString& key, const QString& reason) const { throw LoadError(file_, pathOf(key), reason); }

QJsonValue JsonReader::require(const QString& key) const
{
    const QJsonValue v = object_.value(key);
    if (v.isUndefined()) fail(key, QStringLiteral("missing"));
    return v;
}

QString JsonReader::string(const QString& key) const
{
    const QJsonValue v = require(key);
    if (!v.isString()) fail(key, QStringLiteral("must be a string"));
    return v.toString();
}

QString JsonReader::string(const QString& key, const QString& fallback) const
{
    return has(key) ? string(key) : fallback;
}

double JsonReader::number(const QString& key, std::optional<double> fallback, std::optional<double> min,
                          std::optional<double> max) const
{
    if (!has(key)) {
        if (fallback) return *fallback;
        fail(key, QStringLiteral("missing"));
    }
    const QJsonValue v = object_.value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, QStringLiteral("must be a finite number"));
    const double d = v.toDouble();
    if (min && d < *min) fail(key, QStringLiteral("must be at least %1, got %2").arg(*min).arg(d));
    if (max && d > *max) fail(key, QStringLiteral("must be at most %1, got %2").arg(*max).arg(d));
    return d;
}

int JsonReader::integer(const QString& key, std::optional<int> fallback, std::optional<int> min,
                        std::optional<int> max) const
{
    if (!has(key)) {
        if (fallback) return *fallback;
        fail(key, QStringLiteral("missing"));
    }
    const QJsonValue v = object_.value(key);
    const double d = v.toDouble(std::nan(""));
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2e9) fail(key, QStringLiteral("must be an integer"));
    const int i = int(d);
    if (min && i < *min) fail(key, QStringLiteral("must be at least %1, got %2").arg(*min).arg(i));
    if (max && i > *max) fail(key, QStringLiteral("must be at most %1, got %2").arg(*max).arg(i));
    return i;
}

bool JsonReader::boolean(const QString& key, std::optional<bool> fallback) const
{
    if (!has(key)) {
        if (fallback) return *fallback;
        fail(key, QStringLiteral("missing"));
    }
    const QJsonValue v = object_.value(key);
    if (!v.isBool()) fail(key, QStringLiteral("must be true or false"));
    return v.toBool();
}

JsonReader JsonReader::object(const QString& key) const
{
    const QJsonValue v = require(key);
    if (!v.isObject()) fail(key, QStringLiteral("must be an object"));
    return JsonReader(file_, v.toObject(), pathOf(key));
}

QList<JsonReader> JsonReader::objects(const QString& key) const
{
    const QJsonValue v = require(key);
    if (!v.isArray()) fail(key, QStringLiteral("must be an array"));
    QList<JsonReader> out;
    const QJsonArray a = v.toArray();
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString p = QStringLiteral("%1[%2]").arg(pathOf(key)).arg(i);
        if (!a[i].isObject()) throw LoadError(file_, p, QStringLiteral("must be an object"));
        out.push_back(JsonReader(file_, a[i].toObject(), p));
    }
    return out;
}

int JsonReader::formatVersion(int newestSupported) const
{
    const int v = integer(QStringLiteral("format_version"), std::nullopt, 1);
    if (v > newestSupported)
        fail(QStringLiteral("format_version"),
             QStringLiteral("version %1 is newer than this program reads (%2); update MicroSim").arg(v).arg(newestSupported));
    return v;
}

}  // namespace curriculum
