#include <curriculum/lesson.h>

#include <QCryptographicHash>
#include <QFile>
#include <QtTest>

class TstLesson : public QObject {
    Q_OBJECT
private slots:
    void builtInLessonsNameLoadableScenes();
    void hashIdentifiesContent();
    void badLessonIsRefused();
};

void TstLesson::builtInLessonsNameLoadableScenes()
{
    const QStringList ids = curriculum::builtInLessonIds();
    QVERIFY(ids.contains(QStringLiteral("handling-basics")));
    for (const QString& id : ids) {
        const auto l = curriculum::loadLesson(id);
        QCOMPARE(l.id, id);  // a lesson file is named after its id
        QVERIFY(l.version >= 1);
        QVERIFY(!l.title.isEmpty());
        QVERIFY(!curriculum::loadScene(l.sceneName).def.vessels.empty());
    }
}

void TstLesson::hashIdentifiesContent()
{
    const auto l = curriculum::loadLesson(QStringLiteral("handling-basics"));
    QFile f(QStringLiteral(":/curriculum/lessons/handling-basics.json"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QByteArray bytes = f.readAll();
    QCOMPARE(l.contentHash, QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
    bytes.replace("\"version\": 1", "\"version\": 2");
    QVERIFY(curriculum::parseLesson(QStringLiteral("x.json"), bytes).contentHash != l.contentHash);
}

void TstLesson::badLessonIsRefused()
{
    try {
        curriculum::parseLesson(QStringLiteral("l.json"), R"({"format_version": 1, "id": "x", "version": 0, "title": "t", "scene": "s"})");
        QFAIL("accepted");
    } catch (const curriculum::LoadError& e) {
        QCOMPARE(e.field(), QStringLiteral("version"));
    }
}

QTEST_GUILESS_MAIN(TstLesson)
#include "tst_lesson.moc"
