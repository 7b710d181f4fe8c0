#pragma once
// Lessons (curriculum/lessons/*.json): an exercise on a scene, with its version
// and content hash so every attempt can name exactly what it was scored against.
#include "scene_loader.h"

namespace curriculum {

struct Lesson {
    QString id;           // stable, e.g. "handling-basics"
    int version = 1;      // bumped whenever scoring-relevant content changes
    QString title;
    QString description;
    QString sceneName;    // built-in scene name or path relative to nothing (see README)
    QByteArray contentHash;  // SHA-256 hex of the lesson file's bytes
    QString source;
};

Lesson parseLesson(const QString& file, const QByteArray& bytes);
// A built-in lesson id or a path to a lesson file. Throws LoadError.
Lesson loadLesson(const QString& idOrPath);
QStringList builtInLessonIds();

}  // namespace curriculum
