// app/cli/speaker_where_option.h: the --speaker-where KEY=VALUE option of the query commands.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/analysis/speaker_filter.h"

namespace prosodb::cli {

// Adds --speaker-where KEY=VALUE (repeatable, all must hold) into texts. A value without '=' or
// with an empty key is a usage error (exit code 2) at parse time.
void addSpeakerWhereOption(CLI::App& command, std::vector<std::string>& texts);

// The parsed conditions of addSpeakerWhereOption's texts (kInvalidArgument as
// analysis::parseSpeakerCondition for any the option did not check).
std::vector<analysis::SpeakerCondition> speakerConditions(const std::vector<std::string>& texts);

}  // namespace prosodb::cli
