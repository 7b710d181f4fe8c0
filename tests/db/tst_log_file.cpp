// The log file: warnings and errors only, rotated, owner-only.
#include <db/log_file.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

class TstLogFile : public QObject {
    Q_OBJECT
private slots:
    void rotatesAndKeepsOnlyWarnings();
};

void TstLogFile::rotatesAndKeepsOnlyWarnings()
{
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("logs/microsim.log"));
    db::installLogFile(path, 300, 2);
    qDebug("debug line that stays out");
    for (int i = 0; i < 40; ++i) qWarning("warning number %d with some padding to fill the file", i);
    qCritical("the last critical");
    db::uninstallLogFile();
    QVERIFY(QFileInfo::exists(path));
    QVERIFY(QFileInfo::exists(path + QStringLiteral(".1")));
    QVERIFY(QFileInfo::exists(path + QStringLiteral(".2")));
    QVERIFY(!QFileInfo::exists(path + QStringLiteral(".3")));
    for (const QString& f : {path, path + QStringLiteral(".1"), path + QStringLiteral(".2")}) {
        QVERIFY2(QFileInfo(f).size() < 300 + 120, qPrintable(f));  // one line past the limit at most
        QVERIFY((QFileInfo(f).permissions() & (QFileDevice::ReadOther | QFileDevice::ReadGroup)) == 0);
    }
    QFile cur(path);
    QVERIFY(cur.open(QIODevice::ReadOnly));
    const QByteArray text = cur.readAll();
    QVERIFY(text.contains("critical the last critical"));
    QVERIFY(!text.contains("debug line"));
    QFile oldest(path + QStringLiteral(".2"));
    QVERIFY(oldest.open(QIODevice::ReadOnly));
    QVERIFY(oldest.readAll().contains("warning number"));
}

QTEST_GUILESS_MAIN(TstLogFile)
#include "tst_log_file.moc"
