// app/pipeline/rig_lookup.cpp: shipped rig files by name; the importers read them, fitting checks them.
#include "app/pipeline/rig_lookup.h"

#include "app/pipeline/data_dir.h"
#include "importers/rig_file.h"
#include "importers/viseme_targets_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

namespace {

fitting::RigDefinition validatedRig(fitting::RigDefinition rig, const std::string& where) {
    try {
        fitting::validateRig(rig);
    } catch (const schema::Error& e) {
        throw e.within(where);
    }
    return rig;
}

}  // namespace

fitting::RigDefinition rigFromJson(const std::string& json, const std::string& where) {
    return validatedRig(importers::parseRig(json, where), where);
}

std::filesystem::path defaultRigPath() { return shippedRigDir() / "default_rig.json"; }

fitting::RigDefinition loadRig(const std::string& nameOrPath) {
    const std::filesystem::path path = nameOrPath == "default" ? defaultRigPath() : std::filesystem::path(nameOrPath);
    return validatedRig(importers::readRigFile(path), path.string());
}

std::filesystem::path defaultVisemeTargetsPath() { return shippedRigDir() / "viseme_targets.json"; }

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
