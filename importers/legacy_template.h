// importers/legacy_template.h: EMU legacy database templates (.tpl): levels, links, label files,
// paths, tracks.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "importers/emudb.h"
#include "schema/hierarchy.h"

namespace prosodb::importers {

// "labfile Phonetic :type SEGMENT :extension lab :time-factor 1000": the level whose times
// (and first labels) live in <bundle>.<extension> xlabel files.
struct LegacyLabFileDef {
    std::string level;
    std::string extension;
    schema::LevelType type = schema::LevelType::kSegment;  // :type; SEGMENT when absent.
    double timeFactor = 1000;  // :time-factor, milliseconds per file unit (1000: seconds).
    int lineNumber = 0;
};

// "track dft dft": signal `name` is in <bundle>.<extension>. The track named "samples" is the
// media.
struct LegacyTrackDef {
    std::string name;
    std::string extension;
};

// What a template says about a legacy database.
struct LegacyTemplate {
    std::string name;                // The file's stem ("ae").
    schema::HierarchyDef hierarchy;  // Levels in first-mention order, links, label groups.
    std::vector<LegacyLabFileDef> labFiles;
    std::vector<LegacyTrackDef> tracks;
    // "path lab labels": the folder (relative to the template's, may hold * wildcards) of the
    // files with that extension, in file order.
    std::vector<std::pair<std::string, std::string>> paths;
    std::vector<std::pair<std::string, std::string>> settings;  // "set KEY VALUE...".

    // The folder pattern given for an extension, or nullptr.
    const std::string* pathFor(const std::string& extension) const;
    // The value of a "set" line, or "".
    std::string setting(const std::string& key) const;
    // The media extension: the "samples" track's, else "set PrimaryExtension", else "wav".
    std::string mediaExtension() const;
    // The other tracks as emuDB SSFF track definitions (columnName = name, as emuR converts them).
    std::vector<EmuSsffTrackDef> ssffTracks() const;
    const LegacyLabFileDef* labFileFor(const std::string& level) const;
};

// Parses a template as emuR's converter reads it. Lines are trimmed; blank lines and lines
// starting with "!" are comments. Directives:
//   level NAME [PARENT [many-to-many|one-to-many|one-to-one]]  an ITEM level (once) and a link
//                                                          PARENT -> NAME (ONE_TO_MANY default)
//   labfile NAME :type SEGMENT|EVENT :extension EXT [:time-factor F] [:format ...]
//   label LEVEL ATTRIBUTE                                  a parallel label of LEVEL
//   legal ATTRIBUTE GROUP LABEL...                         a label group of that attribute
//   path EXT FOLDER, track NAME EXT, set KEY VALUE...
// Other directives are ignored, as emuR does. kParse "where:line: ..." for a directive with
// too few fields, a :key without a value, an unknown :type or link kind, a time factor that
// is not a positive number, a label or legal line naming an unknown level or attribute, a
// link whose parent level is never declared, a link or attribute given twice, a labfile
// without :extension. (A cycle of links is refused when the corpus stores the hierarchy.)
LegacyTemplate parseLegacyTemplate(std::string_view text,
                                   const std::string& where,
                                   const std::string& name);
// Reads a file (kIo when unreadable; kParse when over 16 MiB), named after its stem.
LegacyTemplate readLegacyTemplate(const std::filesystem::path& path);

}  // namespace prosodb::importers
