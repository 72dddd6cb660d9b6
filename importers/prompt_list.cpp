// importers/prompt_list.cpp: prompt lists (bundle<TAB>text) and folders of per-recording texts.
#include "importers/prompt_list.h"

#include <algorithm>
#include <map>
#include <system_error>

#include <fmt/format.h>

#include "importers/internal/label_text.h"
#include "schema/error.h"

namespace prosodb::importers {

using schema::Error;
using schema::ErrorKind;

namespace {

// Runs of spaces, tabs and line ends become one space; the ends are trimmed.
std::string foldedPromptText(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    bool space = false;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            space = !out.empty();
            continue;
        }
        if (space) out += ' ';
        space = false;
        out += c;
    }
    return out;
}

// An HTK or MFA-style timed label line: two numbers first ("0 3500000 sil", "0.00 0.35 sil").
bool isTimedLabelLine(std::string_view line) {
    const auto fields = whitespaceFields(line);
    double a = 0;
    double b = 0;
    return fields.size() >= 2 && parseFiniteDouble(fields[0], a) && parseFiniteDouble(fields[1], b);
}

std::string promptFileText(const std::filesystem::path& path) {
    const std::string text = readBoundedText(path, kMaxPromptListBytes);
    const std::vector<std::string_view> lines = textLines(text);
    const bool timed =
        !lines.empty() &&
        std::all_of(lines.begin(), lines.end(),
                    [](std::string_view l) { return trimmed(l).empty() || isTimedLabelLine(l); }) &&
        std::any_of(lines.begin(), lines.end(),
                    [](std::string_view l) { return !trimmed(l).empty(); });
    if (timed) {
        throw Error(ErrorKind::kParse, path.string(),
                    "holds timed labels (start end label), not the text that was read; "
                    "import it with `prosodb import lab` or give the prompts as text");
    }
    std::string joined;
    for (const std::string_view l : lines) {
        joined += l;
        joined += ' ';
    }
    std::string folded = foldedPromptText(joined);
    if (folded.size() > kMaxPromptBytes) {
        throw Error(ErrorKind::kParse, path.string(),
                    fmt::format("a prompt of {} bytes is over the limit of {}", folded.size(),
                                kMaxPromptBytes));
    }
    return folded;
}

std::vector<Prompt> readPromptFolder(const std::filesystem::path& folder) {
    std::map<std::string, Prompt> byBundle;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::filesystem::path& path = entry.path();
        const std::string ext = path.extension().string();
        if ((ext != ".txt" && ext != ".lab") || !entry.is_regular_file()) continue;
        const std::string bundle = path.stem().string();
        Prompt prompt{bundle, promptFileText(path), path.string()};
        const auto [it, added] = byBundle.emplace(bundle, prompt);
        if (!added) {
            throw Error(ErrorKind::kConflict, folder.string(),
                        fmt::format("bundle {} has two prompt files, {} and {}; keep one", bundle,
                                    it->second.where, prompt.where));
        }
    }
    if (ec) throw Error(ErrorKind::kIo, folder.string(), "cannot list: " + ec.message());
    if (byBundle.empty()) {
        throw Error(ErrorKind::kNotFound, folder.string(),
                    "holds no prompt files (BUNDLE.txt or BUNDLE.lab)");
    }
    std::vector<Prompt> prompts;
    for (auto& [name, prompt] : byBundle) prompts.push_back(std::move(prompt));
    return prompts;
}

}  // namespace

std::vector<Prompt> parsePromptList(std::string_view text, const std::string& where) {
    std::vector<Prompt> prompts;
    std::map<std::string, std::size_t> lineOf;
    const std::vector<std::string_view> lines = textLines(text);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string place = fmt::format("{}:{}", where, i + 1);
        const std::string_view line = lines[i];
        const std::string_view content = trimmed(line);
        if (content.empty() || content.front() == '#') continue;
        const std::size_t tab = line.find('\t');
        if (tab == std::string_view::npos) {
            throw Error(ErrorKind::kParse, place,
                        "expected `bundle<TAB>text`, found no tab in the line");
        }
        std::string bundle(trimmed(line.substr(0, tab)));
        if (bundle.empty()) throw Error(ErrorKind::kParse, place, "the bundle name is empty");
        std::string promptText = foldedPromptText(line.substr(tab + 1));
        if (promptText.size() > kMaxPromptBytes) {
            throw Error(ErrorKind::kParse, place,
                        fmt::format("a prompt of {} bytes is over the limit of {}",
                                    promptText.size(), kMaxPromptBytes));
        }
        const auto [it, added] = lineOf.emplace(bundle, i + 1);
        if (!added) {
            throw Error(
                ErrorKind::kParse, place,
                fmt::format("bundle {} has a prompt on line {} already", bundle, it->second));
        }
        prompts.push_back({std::move(bundle), std::move(promptText), place});
    }
    return prompts;
}

std::vector<Prompt> readPrompts(const std::filesystem::path& listOrFolder) {
    std::error_code ec;
    if (!std::filesystem::exists(listOrFolder, ec))
        throw Error(ErrorKind::kNotFound, listOrFolder.string(), "no such file or folder");
    if (std::filesystem::is_directory(listOrFolder, ec)) return readPromptFolder(listOrFolder);
    const std::string text = readBoundedText(listOrFolder, kMaxPromptListBytes);
    return parsePromptList(text, listOrFolder.string());
}

}  // namespace prosodb::importers
