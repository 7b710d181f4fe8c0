#include "load_error.h"

namespace curriculum {

namespace {
QString compose(const QString& file, const QString& field, const QString& reason)
{
    return field.isEmpty() ? QStringLiteral("%1: %2").arg(file, reason)
                           : QStringLiteral("%1: %2: %3").arg(file, field, reason);
}
}  // namespace

LoadError::LoadError(QString file, QString field, QString reason)
    : std::runtime_error(compose(file, field, reason).toStdString()),
      file_(std::move(file)), field_(std::move(field)), reason_(std::move(reason))
{
}

QString LoadError::message() const { return compose(file_, field_, reason_); }

}  // namespace curriculum
