#pragma once
// Argon2id password hashes through libsodium (crypto_pwhash_str, interactive
// limits). No home-made crypto.
#include <QByteArray>
#include <QString>

namespace db {

QByteArray hashPassword(const QString& password);
bool verifyPassword(const QByteArray& storedHash, const QString& password);

}  // namespace db
