// app/analysis/speaker_filter.h: --speaker-where, keeping the hits of speakers whose metadata
// match.
#pragma once

#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "db/corpus.h"
#include "db/eql/result.h"

namespace prosodb::analysis {

// KEY=VALUE on a speaker's metadata (the JSON object `prosodb speakers import` sets). The key
// `name` is the speaker's name. A number in the metadata matches a VALUE that reads as the same
// number ("age=40" matches 40 and 40.0); anything else matches its text exactly ("sex=f").
struct SpeakerCondition {
    std::string key;
    std::string value;
};

// Parses "KEY=VALUE" (split at the first '='; VALUE may be empty). kInvalidArgument naming the
// text when it has no '=' or the key is empty.
SpeakerCondition parseSpeakerCondition(std::string_view text);

// The ids of the bundles whose session's speaker meets every condition (all must hold); a bundle
// of a session without a speaker meets none. kNotFound for a key that no speaker has (neither in
// its metadata nor `name`), naming it and listing the keys that exist.
std::set<schema::RowId> bundlesOfSpeakersWhere(db::Corpus& corpus,
                                               std::span<const SpeakerCondition> conditions);

// Removes from rows the hits whose bundle is not in bundlesOfSpeakersWhere, keeping their order.
// No conditions: rows are left as they are (and the corpus is not read). Errors as above.
void keepSpeakersWhere(db::Corpus& corpus,
                       std::span<const SpeakerCondition> conditions,
                       db::eql::ResultList& rows);

}  // namespace prosodb::analysis
