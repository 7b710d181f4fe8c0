// `microsim-cli scene info LESSON|SCENE [--json]` and `scene list [--json]`:
// what a lesson's scene holds, built through simcore exactly as a run builds it.
#include "cli_command.h"

#include <curriculum/lesson.h>
#include <curriculum/scene_loader.h>
#include <simcore/definition_error.h>
#include <simcore/tissue/vessel_builder.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace microsim::cli {
namespace {

int sceneInfo(QStringList args)
{
    const bool json = takeFlag(args, QStringLiteral("--json"));
    if (args.size() != 1) return usageError(QStringLiteral("usage: microsim-cli scene info LESSON|SCENE [--json]"));
    const QString what = args.first();
    try {
        QJsonObject doc;
        QString sceneName = what;
        // A lesson id (or lesson file) names its scene; otherwise take it as a scene.
        if (curriculum::builtInLessonIds().contains(what) || what.contains(QLatin1String("lessons/"))) {
            const curriculum::Lesson lesson = curriculum::loadLesson(what);
            doc.insert(QStringLiteral("lesson"), QJsonObject{{"id", lesson.id},
                                                             {"version", lesson.version},
                                                             {"title", lesson.title},
                                                             {"content_hash", QString::fromLatin1(lesson.contentHash)}});
            sceneName = lesson.sceneName;
        }
        const curriculum::LoadedScene scene = curriculum::loadScene(sceneName);
        QJsonArray objects;
        int totalNodes = 0;
        for (const auto& v : scene.def.vessels) {
            const simcore::BuiltVessel built = simcore::buildVessel(v.vessel);
            int fixed = 0;
            for (auto f : built.mesh.fixed) fixed += f;
            totalNodes += int(built.mesh.nodeCount());
            const bool sheet = v.vessel.shape == simcore::VesselShape::Sheet;
            QJsonObject o{{"name", QString::fromStdString(v.name)},
                                       {"type", sheet ? "membrane" : "vessel"},
                                       {"nodes", int(built.mesh.nodeCount())},
                                       {"fixed_nodes", fixed},
                                       {"links", int(built.mesh.linkCount())},
                                       {"triangles", int(built.mesh.triangles.size())},
                                       {"outer_radius_mm", v.vessel.outerRadius_mm},
                                       {"wall_thickness_mm", v.vessel.wallThickness_mm},
                                       {"length_mm", v.vessel.length_mm}};
            if (sheet) {
                o.remove(QStringLiteral("outer_radius_mm"));
                o.remove(QStringLiteral("wall_thickness_mm"));
                o.insert(QStringLiteral("width_mm"), v.vessel.width_mm);
                o.insert(QStringLiteral("thickness_mm"), v.vessel.wallThickness_mm);
            }
            objects.append(o);
        }
        if (scene.def.suture) {
            const simcore::SutureObjectDef& s = *scene.def.suture;
            objects.append(QJsonObject{{"name", QString::fromStdString(s.name)},
                                       {"type", "suture"},
                                       {"length_mm", s.suture.length_mm},
                                       {"segment_length_mm", s.suture.segmentLength_mm},
                                       {"diameter_mm", s.suture.diameter_mm},
                                       {"needle_chord_mm", s.suture.needleChord_mm},
                                       {"held_by", QString::fromStdString(s.heldBy)}});
        }
        for (const simcore::InstrumentObjectDef& i : scene.def.instruments)
            objects.append(QJsonObject{{"name", QString::fromStdString(i.name)},
                                       {"type", "instrument"},
                                       {"tool", i.tool.kind == simcore::ToolKind::NeedleHolder  ? "needle_holder"
                                                : i.tool.kind == simcore::ToolKind::MicroScissors ? "micro_scissors"
                                                                                                  : "forceps"},
                                       {"hand", i.hand == simcore::Instrument::Left ? "left" : "right"}});
        doc.insert(QStringLiteral("scene"), QJsonObject{{"name", QString::fromStdString(scene.def.name)},
                                                        {"title", scene.title},
                                                        {"content_hash", QString::fromLatin1(scene.contentHash)}});
        doc.insert(QStringLiteral("objects"), objects);
        doc.insert(QStringLiteral("total_nodes"), totalNodes);
        if (json) {
            printOut(QString::fromUtf8(QJsonDocument(doc).toJson(QJsonDocument::Indented)));
        } else {
            printOut(QStringLiteral("scene %1 (%2): %3 objects, %4 nodes")
                         .arg(QString::fromStdString(scene.def.name), scene.title)
                         .arg(objects.size())
                         .arg(totalNodes));
        }
        return 0;
    } catch (const curriculum::LoadError& e) {
        return usageError(e.message());
    } catch (const simcore::DefinitionError& e) {
        return usageError(QStringLiteral("%1: %2").arg(what, QString::fromUtf8(e.what())));
    }
}

int sceneList(QStringList args)
{
    const bool json = takeFlag(args, QStringLiteral("--json"));
    const QStringList scenes = curriculum::builtInSceneNames();
    const QStringList lessons = curriculum::builtInLessonIds();
    if (json) {
        printOut(QString::fromUtf8(QJsonDocument(QJsonObject{{"scenes", QJsonArray::fromStringList(scenes)},
                                                             {"lessons", QJsonArray::fromStringList(lessons)}})
                                       .toJson(QJsonDocument::Indented)));
    } else {
        printOut(QStringLiteral("scenes: %1\nlessons: %2").arg(scenes.join(QLatin1String(", ")), lessons.join(QLatin1String(", "))));
    }
    return 0;
}

int runScene(const CliContext& ctx)
{
    QStringList args = ctx.args;
    if (args.isEmpty()) return usageError(QStringLiteral("usage: microsim-cli scene info|list ..."));
    const QString sub = args.takeFirst();
    if (sub == QLatin1String("info")) return sceneInfo(args);
    if (sub == QLatin1String("list")) return sceneList(args);
    return usageError(QStringLiteral("unknown 'scene' sub-command '%1' (info, list)").arg(sub));
}

const CliRegistration reg{{"scene", "describe built-in lessons and scenes (info, list)", &runScene}};

}  // namespace
}  // namespace microsim::cli
