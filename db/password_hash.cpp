#include "password_hash.h"

#include "database.h"

#include <sodium.h>

namespace db {

namespace {
void ensureSodium()
{
    static const bool ok = sodium_init() >= 0;
    if (!ok) throw DbError(QStringLiteral("libsodium failed to initialise"));
}
}  // namespace

QByteArray hashPassword(const QString& password)
{
    ensureSodium();
    QByteArray utf8 = password.toUtf8();
    char out[crypto_pwhash_STRBYTES];
    const int rc = crypto_pwhash_str(out, utf8.constData(), static_cast<unsigned long long>(utf8.size()),
                                     crypto_pwhash_OPSLIMIT_INTERACTIVE, crypto_pwhash_MEMLIMIT_INTERACTIVE);
    sodium_memzero(utf8.data(), static_cast<size_t>(utf8.size()));
    if (rc != 0) throw DbError(QStringLiteral("password hashing ran out of memory"));
    return QByteArray(out);
}

bool verifyPassword(const QByteArray& storedHash, const QString& password)
{
    ensureSodium();
    QByteArray utf8 = password.toUtf8();
    const QByteArray h = storedHash + '\0';
    const bool ok = crypto_pwhash_str_verify(h.constData(), utf8.constData(), static_cast<unsigned long long>(utf8.size())) == 0;
    sodium_memzero(utf8.data(), static_cast<size_t>(utf8.size()));
    return ok;
}

}  // namespace db
