// importers/emudb.h: emuDB folders (_DBconfig.json, sessions, bundles, _annot.json) read and
// written.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::importers {

// One ssffTrackDefinition: the track `name` is column `columnName` of the bundle's
// `<bundle>.<fileExtension>` SSFF file.
struct EmuSsffTrackDef {
    std::string name;
    std::string columnName;
    std::string fileExtension;
};

// What _DBconfig.json holds that a corpus needs.
struct EmuDbConfig {
    std::string name;
    std::string uuid;
    std::string mediaExtension = "wav";
    schema::HierarchyDef hierarchy;
    std::vector<EmuSsffTrackDef> ssffTracks;
    // The EMUwebAppConfig object as JSON text; empty: the writer makes a default perspective
    // showing OSCI, SPEC and every SEGMENT and EVENT level.
    std::string webAppConfig;
};

// One _annot.json: items of every level in file order (so seq_idx follows it), and links.
struct EmuBundleAnnotation {
    std::string name;       // The bundle's name.
    std::string annotates;  // Media file name relative to the bundle folder ("msajc003.wav").
    double sampleRate = 0;  // Hz.
    schema::Annotation annotation;
};

struct EmuBundleDir {
    std::string session;  // Folder name without "_ses".
    std::string name;     // Folder name without "_bndl".
    std::filesystem::path dir;
};

// An emuDB folder's config file and bundle folders, sorted by session, then bundle name.
struct EmuDbLayout {
    std::filesystem::path root;
    std::filesystem::path configFile;
    std::vector<EmuBundleDir> bundles;

    std::filesystem::path annotFile(const EmuBundleDir& b) const {
        return b.dir / (b.name + "_annot.json");
    }
};

// Finds `<name>_DBconfig.json` and every `<session>_ses/<bundle>_bndl` folder under root.
// kNotFound when root is not a folder or holds no _DBconfig.json; kParse when it holds more than
// one.
EmuDbLayout scanEmuDb(const std::filesystem::path& root);

// Parses _DBconfig.json text; `where` names the file. kParse ("where:line: ..." for JSON
// syntax, "where: levelDefinitions[2]: ..." for structure) for malformed JSON, missing or
// mistyped fields, unknown level or link types; kInvalidArgument when the hierarchy
// contradicts itself (duplicate levels, a link to an unknown level).
EmuDbConfig parseEmuDbConfig(std::string_view text, const std::string& where);
EmuDbConfig readEmuDbConfig(const std::filesystem::path& path);  // Adds kIo when unreadable.

// Parses _annot.json text against the database's hierarchy. kParse naming the place
// ("where:line" for syntax, "where: levels[6].items[3] (id 147)" for content) when a field is
// missing or mistyped, a level or attribute is not defined, a level's type differs from its
// definition, a SEGMENT lacks sampleStart/sampleDur or has a negative one, an EVENT lacks
// samplePoint, an id repeats, or a link names an id that no item has.
EmuBundleAnnotation parseEmuAnnotation(std::string_view text,
                                       const std::string& where,
                                       const schema::HierarchyDef& hierarchy);
EmuBundleAnnotation readEmuAnnotation(const std::filesystem::path& path,
                                      const schema::HierarchyDef& hierarchy);

// JSON text as emuR writes it: every defined level in order (empty ones too), each item's
// labels for every attribute of its level ("" when the item has none), links with a "label"
// only when they carry one.
std::string emuDbConfigJson(const EmuDbConfig& config);
std::string emuAnnotationJson(const EmuBundleAnnotation& bundle,
                              const schema::HierarchyDef& hierarchy);

// Writes text to a file, replacing it; kIo on failure.
void writeTextFile(const std::filesystem::path& path, std::string_view text);
// A whole text file; kIo when unreadable.
std::string readTextFile(const std::filesystem::path& path);

}  // namespace prosodb::importers
