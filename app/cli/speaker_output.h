// app/cli/speaker_output.h: a corpus's speakers with their metadata, for `prosodb speakers list`
// and `prosodb info`.
#pragma once

#include <ostream>

#include <nlohmann/json.hpp>

#include "db/corpus.h"

namespace prosodb::cli {

// [{"name", "sessions" (how many sessions name the speaker), "metadata" (the stored object; {}
// when it is not JSON)}], by name.
nlohmann::json speakersJson(db::Corpus& corpus);

// A table of name, sessions and one column per metadata key (sex and age first, then the others
// by name); a key a speaker lacks is "-".
void printSpeakersTable(std::ostream& out, const nlohmann::json& speakers);

}  // namespace prosodb::cli
