#pragma once
// Data protection: everything stored about one trainee, exported as one JSON
// document, and the deletion of all of it by an admin.
#include "user.h"

#include <QJsonObject>

namespace db {

class Database;

// The user themself, a supervisor of their cohort, or an admin. Keys:
// format_version, exported_at, user{id,name,display_name,role,active,created_at,cohorts},
// attempts[{...summary..., metrics[], events[], recording_chunks[{seq,t0_s,t1_s,format,data_base64}]}].
// Audited ("trainee.export") in the same transaction as the read.
QJsonObject exportTraineeData(Database& db, const User& actor, qint64 userId);

struct DeletionReport {
    int attempts = 0;
    int events = 0;
    int metrics = 0;
    int recordingChunks = 0;
};
// Admins only, trainees only (other roles are deactivated, not deleted).
// Removes the account, its cohort memberships and every attempt with its
// events, metrics and recordings, in one transaction with an audit entry that
// names the trainee only by id and holds counts, no personal data.
DeletionReport deleteTraineeData(Database& db, const User& actor, qint64 userId);

}  // namespace db
