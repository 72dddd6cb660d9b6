// importers/legacy_emu.h: a legacy EMU database (template, hlb, label files, media) as schema
// annotations.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "importers/hlb_file.h"
#include "importers/lab_file.h"
#include "importers/legacy_template.h"
#include "schema/hierarchy.h"

namespace prosodb::importers {

// One bundle's label file for a labfile level, already parsed.
struct LegacyLabSource {
    const LegacyLabFileDef* def = nullptr;
    LabFile file;
    std::string where;  // The file's path, for messages.
};

struct LegacyAnnotationStats {
    std::size_t keptLinks = 0;
    // Links between levels with no link definition: legacy EMU's transitive "redundant"
    // links (Word -> Phoneme when Word -> Syllable -> Phoneme), dropped as emuR's converter does.
    std::size_t droppedLinks = 0;
};

// One bundle's annotation, as emuR's converter builds it:
// - each level block of the hlb gives that level's items (ids, sequence, labels: label 0 for
//   the level's own attribute, an empty one when the line has none; further labels by the
//   block header); on a labfile level the k-th hlb item takes the times of the k-th mark of
//   the label file (the counts and the first labels must agree);
// - a labfile level the hlb has no block for takes the label file's marks as items, with ids
//   after the largest in use; without an hlb, every labfile level does;
// - of the hlb's links, those between levels that a link definition joins (super to sub);
//   the rest are counted as dropped; repeats are dropped silently.
// Items come in the template's level order. kParse "file:line: ..." for a level or attribute
// the template does not define, an item with more labels than its block names attributes,
// counts or labels that differ between hlb and label file, or a SEGMENT/EVENT level with items
// in the hlb but no label file; lab conversion errors as labItems.
schema::Annotation legacyAnnotation(const LegacyTemplate& tpl,
                                    const HlbFile* hlb,
                                    const std::string& hlbWhere,
                                    const std::vector<LegacyLabSource>& labs,
                                    double rateHz,
                                    LegacyAnnotationStats* stats = nullptr);

// Where one bundle's files are. Empty paths: the file was not found.
struct LegacyBundleFiles {
    std::string session;
    std::string name;
    std::filesystem::path hlb;
    std::vector<std::pair<const LegacyLabFileDef*, std::filesystem::path>>
        labs;  // Found ones only.
    std::filesystem::path media;
    // The SSFF files of the template's tracks other than "samples", found ones only.
    std::vector<std::pair<const LegacyTrackDef*, std::filesystem::path>> tracks;
};

struct LegacyDatabaseLayout {
    std::filesystem::path templateFile;
    LegacyTemplate tpl;
    std::vector<LegacyBundleFiles> bundles;  // Sorted by session, then name.
};

// Reads the template and finds each bundle's files. A "path EXT FOLDER" line gives the folder
// of the files with that extension (relative to the template's folder; "*" components match
// any folder, and the folders they match, joined with "_", name the session as in emuR); when
// that folder does not exist, or the template gives no path, the template's own folder is
// searched instead. Bundles are the stems of the .hlb files; when there are none, those of
// the media files; when there are none either, those of the first labfile level's files.
// Media (<bundle>.<media extension>) is looked for first in mediaDirs and their subfolders (to
// 4 levels: an emuDB's <session>_ses/<bundle>_bndl/ layout is found), then in the template's
// media folder; so are the files of the other tracks (<bundle>.<track extension>, SSFF).
// Bundles without wildcards go to `session`. kNotFound when the template is
// missing or no bundle is found; template errors as readLegacyTemplate.
LegacyDatabaseLayout scanLegacyDatabase(const std::filesystem::path& templateFile,
                                        const std::vector<std::filesystem::path>& mediaDirs,
                                        const std::string& session);

}  // namespace prosodb::importers
