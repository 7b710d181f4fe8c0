#pragma once
#include <QString>

#include <stdexcept>

namespace curriculum {

// A shipped or user-supplied file that cannot be used: names the file, the field
// (a JSON path such as "objects[1].rings") and the reason.
class LoadError : public std::runtime_error {
public:
    LoadError(QString file, QString field, QString reason);
    const QString& file() const { return file_; }
    const QString& field() const { return field_; }
    const QString& reason() const { return reason_; }
    QString message() const;

private:
    QString file_, field_, reason_;
};

}  // namespace curriculum
