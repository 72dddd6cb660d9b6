// app/pipeline/take_measures.cpp: measures into tracks.
#include "app/pipeline/take_measures.h"

#include <nlohmann/json.hpp>

#include "db/take_store.h"
#include "db/track_store.h"
#include "db/transaction.h"
#include "schema/error.h"

namespace prosodb::pipeline {

std::vector<schema::Track> storeTakeMeasures(db::Corpus& corpus,
                                             schema::RowId takeId,
                                             const std::vector<fitting::MarkerMeasure>& measures) {
    if (measures.empty())
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "measure", "no measures given");
    const schema::MocapTake take = corpus.takes().get(takeId);
    std::vector<schema::Track> tracks;
    for (const fitting::MarkerMeasure& m : measures) {
        schema::Track t;
        t.bundleId = take.bundleId;
        t.name = take.name + "." + m.name;
        t.startTime = take.audioOffset;
        t.frameRate = take.frameRate;
        t.unit = "mm";
        t.algorithm = "mocap-distance";
        t.settings = nlohmann::json{{"take", takeId},
                                    {"from", m.from},
                                    {"to", m.to},
                                    {"relative_to_median", m.relativeToMedian}}
                         .dump();
        try {
            t.values = fitting::computeMeasure(take, m);
        } catch (const schema::Error& e) {
            throw e.within("take " + std::to_string(takeId));
        }
        tracks.push_back(std::move(t));
    }
    db::Transaction transaction = corpus.transaction();
    for (schema::Track& t : tracks) t.id = corpus.tracks().put(t);
    transaction.commit();
    return tracks;
}

}  // namespace prosodb::pipeline
