#pragma once
// Reads typed fields from a JSON object and throws LoadError naming the file and
// the field's JSON path when one is missing, of the wrong type or out of range.
#include "load_error.h"

#include <QJsonArray>
#include <QJsonObject>

#include <optional>

namespace curriculum {

class JsonReader {
public:
    JsonReader(QString file, QJsonObject object, QString path = {});

    // Parses a whole document; the root must be an object.
    static JsonReader fromBytes(const QString& file, const QByteArray& bytes);
    // Reads a file (a Qt resource path or a file system path).
    static JsonReader fromFile(const QString& path);

    QString string(const QString& key) const;
    QString string(const QString& key, const QString& fallback) const;
    double number(const QString& key, std::optional<double> fallback = std::nullopt,
                  std::optional<double> min = std::nullopt, std::optional<double> max = std::nullopt) const;
    int integer(const QString& key, std::optional<int> fallback = std::nullopt,
                std::optional<int> min = std::nullopt, std::optional<int> max = std::nullopt) const;
    bool boolean(const QString& key, std::optional<bool> fallback = std::nullopt) const;
    bool has(const QString& key) const { return object_.contains(key); }
    JsonReader object(const QString& key) const;
    QList<JsonReader> objects(const QString& key) const;  // an array of objects

    // The format_version check every documented format starts with.
    int formatVersion(int newestSupported) const;

    [[noreturn]] void fail(const QString& key, const QString& reason) const;
    const QString& file() const { return file_; }
    QString pathOf(const QString& key) const;

private:
    QJsonValue require(const QString& key) const;
    QString file_;
    QJsonObject object_;
    QString path_;
};

}  // namespace curriculum
