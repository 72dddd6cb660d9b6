// app/cli/speaker_where_option.cpp: --speaker-where, checked when parsed.
#include "app/cli/speaker_where_option.h"

namespace prosodb::cli {

void addSpeakerWhereOption(CLI::App& command, std::vector<std::string>& texts) {
    const CLI::Validator keyValue(
        [](std::string& text) -> std::string {
            const std::size_t eq = text.find('=');
            if (eq == std::string::npos || eq == 0)
                return "'" + text + "' is not KEY=VALUE (e.g. sex=f, age=40, name=a)";
            return {};
        },
        "KEY=VALUE");
    command
        .add_option("--speaker-where", texts,
                    "Only hits of speakers whose metadata KEY is VALUE (prosodb speakers import; "
                    "numbers compare as numbers, the key name is the speaker's name); "
                    "repeatable, all must hold")
        ->check(keyValue)
        ->allow_extra_args(false);
}

std::vector<analysis::SpeakerCondition> speakerConditions(const std::vector<std::string>& texts) {
    std::vector<analysis::SpeakerCondition> out;
    for (const std::string& t : texts) out.push_back(analysis::parseSpeakerCondition(t));
    return out;
}

}  // namespace prosodb::cli
