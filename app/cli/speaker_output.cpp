// app/cli/speaker_output.cpp: speakers as JSON and as a table.
#include "app/cli/speaker_output.h"

#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/cli/output.h"
#include "db/session_store.h"

namespace prosodb::cli {

nlohmann::json speakersJson(db::Corpus& corpus) {
    using nlohmann::json;
    std::map<std::string, int> sessions;
    for (const schema::Session& s : corpus.sessions().sessions())
        if (!s.speakerName.empty()) ++sessions[s.speakerName];
    json out = json::array();
    for (const schema::Speaker& s : corpus.sessions().speakers()) {
        json metadata = json::parse(s.metadata, nullptr, false);
        if (!metadata.is_object()) metadata = json::object();
        out.push_back({{"name", s.name}, {"sessions", sessions[s.name]}, {"metadata", metadata}});
    }
    return out;
}

void printSpeakersTable(std::ostream& out, const nlohmann::json& speakers) {
    std::set<std::string> keys;
    for (const auto& s : speakers)
        for (const auto& [key, value] : s["metadata"].items()) keys.insert(key);
    std::vector<std::string> columns{"name", "sessions"};
    for (const char* first : {"sex", "age"})
        if (keys.erase(first)) columns.emplace_back(first);
    columns.insert(columns.end(), keys.begin(), keys.end());
    std::vector<bool> numeric{false, true};
    for (std::size_t c = 2; c < columns.size(); ++c) {
        bool allNumbers = true;
        for (const auto& s : speakers)
            if (s["metadata"].contains(columns[c]) && !s["metadata"][columns[c]].is_number())
                allNumbers = false;
        numeric.push_back(allNumbers);
    }
    Table table(columns, numeric);
    for (const auto& s : speakers) {
        std::vector<std::string> row{s["name"].get<std::string>(),
                                     std::to_string(s["sessions"].get<int>())};
        for (std::size_t c = 2; c < columns.size(); ++c) {
            const auto& m = s["metadata"];
            if (!m.contains(columns[c]))
                row.emplace_back("-");
            else if (m[columns[c]].is_string())
                row.push_back(m[columns[c]].get<std::string>());
            else
                row.push_back(m[columns[c]].dump());
        }
        table.add(std::move(row));
    }
    table.print(out);
}

}  // namespace prosodb::cli
