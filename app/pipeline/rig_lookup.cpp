// app/pipeline/rig_lookup.cpp: shipped rig files by name; the importers read them, fitting checks
// them.
#include "app/pipeline/rig_lookup.h"

#include "app/analysis/fitted_rig.h"
#include "app/platform/data_dir.h"
#include "importers/rig_file.h"
#include "importers/viseme_targets_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

std::filesystem::path defaultRigPath() {
    return platform::shippedRigDir() / "default_rig.json";
}

fitting::RigDefinition loadRig(const std::string& nameOrPath) {
    const std::filesystem::path path =
        nameOrPath == "default" ? defaultRigPath() : std::filesystem::path(nameOrPath);
    return analysis::validatedRig(importers::readRigFile(path), path.string());
}

std::filesystem::path defaultVisemeTargetsPath() {
    return platform::shippedRigDir() / "viseme_targets.json";
}

fitting::VisemeTable loadVisemeTargets(const std::string& nameOrPath) {
    const std::filesystem::path path =
        nameOrPath == "default" ? defaultVisemeTargetsPath() : std::filesystem::path(nameOrPath);
    fitting::VisemeTable table = importers::readVisemeTargetsFile(path);
    try {
        fitting::validateVisemeTable(table);
    } catch (const schema::Error& e) {
        throw e.within(path.string());
    }
    return table;
}

}  // namespace prosodb::pipeline
