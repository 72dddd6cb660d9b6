// importers/prompt_list.h: what each recording's speaker read, from a prompt list or from text
// files beside the audio.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace prosodb::importers {

// One recording's text. `bundle` is a bundle name ("msajc003") or "session/bundle" when the list
// names the session too; `where` is "file:line" (a list) or the text file's path (a folder).
struct Prompt {
    std::string bundle;
    std::string text;  // Whitespace runs folded to one space, trimmed; may be empty.
    std::string where;
};

// Limits that keep a damaged file from exhausting memory.
constexpr std::size_t kMaxPromptListBytes = 64u << 20;
constexpr std::size_t kMaxPromptBytes = 64u << 10;

// A prompt list: lines of `bundle<TAB>text`; blank lines and lines starting with '#' are
// skipped, a UTF-8 byte-order mark and CR line ends are accepted. kParse "where:line: problem"
// for a line without a tab, an empty bundle name, a bundle named twice (both lines named), or a
// prompt over kMaxPromptBytes.
std::vector<Prompt> parsePromptList(std::string_view text, const std::string& where);

// Reads prompts from a list file (as parsePromptList) or from a folder of BUNDLE.txt and
// BUNDLE.lab files (emuR's txt collections, MFA's corpora: the whole file is the text), sorted
// by bundle. In a folder, kConflict when one bundle has both a .txt and a .lab file, kParse when
// a .lab file holds timed labels (lines of "start end label") rather than text. kNotFound when
// the path does not exist or a folder has no such files; kIo when a file cannot be read; kParse
// for a file over kMaxPromptListBytes.
std::vector<Prompt> readPrompts(const std::filesystem::path& listOrFolder);

}  // namespace prosodb::importers
