// app/cli/schema_command.cpp: `prosodb schema CORPUS` (the definitions, as a table or in emuDB's
// DBconfig vocabulary) and its subcommands that change them, each an undoable edit.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "db/corpus.h"
#include "db/hierarchy_store.h"
#include "db/schema_editor.h"
#include "db/track_store.h"
#include "importers/emudb.h"
#include "importers/ssff_tracks.h"
#include "schema/error.h"

namespace prosodb::cli {

namespace {

using schema::Error;
using schema::ErrorKind;

struct SchemaOptions {
    std::string corpus;
    std::string user;
    Format format = Format::kTable;
    std::string name;
    std::string other;
    std::string third;
    std::string type;
    std::vector<std::string> labels;
    bool force = false;
    bool clear = false;
    bool global = false;
};

std::string schemaUser(const SchemaOptions& o) {
    if (!o.user.empty()) return o.user;
    const char* user = std::getenv("USER");
    return user && *user ? user : "prosodb";
}

// LEVEL or LEVEL:ATTRIBUTE; an empty attribute is the level's own.
std::pair<std::string, std::string> splitAttribute(const std::string& spec) {
    const std::size_t colon = spec.find(':');
    if (colon == std::string::npos) return {spec, ""};
    return {spec.substr(0, colon), spec.substr(colon + 1)};
}

// One definition per track name, as export emudb writes them.
std::vector<importers::EmuSsffTrackDef> trackDefinitions(db::Corpus& corpus) {
    std::vector<importers::EmuSsffTrackDef> out;
    std::set<std::string> seen;
    for (const db::TrackSummary& s : corpus.tracks().list()) {
        if (!seen.insert(s.name).second) continue;
        const auto track = corpus.tracks().find(s.bundleId, s.name);
        if (!track) continue;
        const importers::SsffPlace place = importers::ssffPlace(*track);
        if (track->name == place.fileExtension + "." + place.column) continue;
        out.push_back({track->name, place.column, place.fileExtension});
    }
    return out;
}

void printSchema(db::Corpus& corpus, Format format) {
    const db::CorpusMeta meta = corpus.meta();
    importers::EmuDbConfig config;
    config.name = meta.name;
    config.uuid = meta.uuid;
    config.hierarchy = corpus.hierarchy().definitions();
    config.ssffTracks = trackDefinitions(corpus);
    if (format == Format::kJson) {
        nlohmann::ordered_json doc =
            nlohmann::ordered_json::parse(importers::emuDbConfigJson(config));
        doc.erase("EMUwebAppConfig");
        if (!doc.contains("labelGroups")) doc["labelGroups"] = nlohmann::ordered_json::array();
        std::cout << doc.dump(2) << '\n';
        return;
    }
    const auto groupText = [](const std::vector<schema::LabelGroup>& groups) {
        std::vector<std::string> parts;
        for (const auto& g : groups)
            parts.push_back(fmt::format("{}={}", g.name, fmt::join(g.values, ",")));
        return fmt::format("{}", fmt::join(parts, " "));
    };
    std::map<std::string, std::int64_t> counts;
    for (const db::LevelCount& c : corpus.hierarchy().itemCounts()) counts[c.level] = c.items;
    Table levels({"level", "type", "items", "attribute", "legal labels", "label groups"},
                 {false, false, true, false, false, false});
    for (const schema::LevelDef& l : config.hierarchy.levels) {
        for (std::size_t i = 0; i < l.attributes.size(); ++i) {
            const schema::AttributeDef& a = l.attributes[i];
            levels.add({i == 0 ? l.name : "", i == 0 ? schema::levelTypeName(l.type) : "",
                        i == 0 ? std::to_string(counts[l.name]) : "", a.name,
                        fmt::format("{}", fmt::join(a.legalLabels, " ")),
                        groupText(a.labelGroups)});
        }
    }
    std::cout << "levels\n";
    levels.print(std::cout);
    Table links({"super", "sub", "type"});
    for (const schema::LinkDef& k : config.hierarchy.links)
        links.add({k.superLevel, k.subLevel, schema::linkTypeName(k.type)});
    std::cout << "\nlinks\n";
    links.print(std::cout);
    Table groups({"group", "labels"});
    for (const schema::LabelGroup& g : config.hierarchy.labelGroups)
        groups.add({g.name, fmt::format("{}", fmt::join(g.values, " "))});
    std::cout << "\nglobal label groups\n";
    groups.print(std::cout);
    Table tracks({"track", "column", "file extension"});
    for (const auto& t : config.ssffTracks) tracks.add({t.name, t.columnName, t.fileExtension});
    std::cout << "\ntracks\n";
    tracks.print(std::cout);
}

// Adds a subcommand whose callback opens the corpus, runs `change` and reports it.
template <typename Change>
CLI::App* addChange(CLI::App& schema,
                    const std::shared_ptr<SchemaOptions>& o,
                    const char* name,
                    const char* help,
                    Change change) {
    CLI::App* command = schema.add_subcommand(name, help);
    command->callback([o, change] {
        db::Corpus corpus = db::Corpus::open(o->corpus);
        db::SchemaEditor editor(corpus, schemaUser(*o));
        const db::SchemaChange r = change(editor, *o);
        if (r.edit == 0) {
            std::cerr << r.summary << "; nothing changed\n";
            return;
        }
        std::cerr << "edit " << r.edit << ": " << r.summary << " (undo with `prosodb edit "
                  << o->corpus << " undo`)\n";
    });
    return command;
}

schema::LevelType levelTypeOption(const std::string& name) {
    const auto type = schema::levelTypeFromName(name);
    if (!type)
        throw Error(ErrorKind::kInvalidArgument, "--type " + name,
                    "expected ITEM, SEGMENT or EVENT");
    return *type;
}

void addSchemaCommand(CLI::App& app) {
    auto o = std::make_shared<SchemaOptions>();
    CLI::App* schema = app.add_subcommand(
        "schema",
        "Show the corpus's levels, attributes, legal labels, label groups, link definitions and "
        "tracks, or change them (each change one edit that `edit undo` reverts)");
    schema->add_option("CORPUS", o->corpus, "Corpus file")->required();
    schema->add_option("--user", o->user, "Who edits, for the log (default: $USER)");
    addFormatOption(*schema, o->format);
    schema->require_subcommand(0, 1);
    schema->callback([o, schema] {
        if (!schema->get_subcommands().empty()) return;
        db::Corpus corpus = db::Corpus::open(o->corpus, db::OpenMode::kReadOnly);
        printSchema(corpus, o->format);
    });

    const std::vector<std::string> levelTypes{"ITEM", "SEGMENT", "EVENT"};
    const std::vector<std::string> linkTypes{"ONE_TO_MANY", "MANY_TO_MANY", "ONE_TO_ONE"};

    CLI::App* addLevel = addChange(*schema, o, "add-level",
                                   "Add a level (last in order) with an attribute of its name",
                                   [](db::SchemaEditor& e, SchemaOptions& x) {
                                       return e.addLevel(x.name, levelTypeOption(x.type));
                                   });
    addLevel->add_option("NAME", o->name, "The level's name")->required();
    addLevel->add_option("--type", o->type, "ITEM, SEGMENT or EVENT")
        ->required()
        ->check(CLI::IsMember(levelTypes));

    CLI::App* renameLevel = addChange(
        *schema, o, "rename-level", "Rename a level (its own attribute follows)",
        [](db::SchemaEditor& e, SchemaOptions& x) { return e.renameLevel(x.name, x.other); });
    renameLevel->add_option("OLD", o->name, "The level's name")->required();
    renameLevel->add_option("NEW", o->other, "Its new name")->required();

    CLI::App* removeLevel = addChange(
        *schema, o, "remove-level",
        "Remove a level and its link definitions; refused while it holds items, unless --force",
        [](db::SchemaEditor& e, SchemaOptions& x) { return e.removeLevel(x.name, x.force); });
    removeLevel->add_option("NAME", o->name, "The level's name")->required();
    removeLevel->add_flag("--force", o->force, "Also delete its items and their links");

    CLI::App* addAttribute = addChange(
        *schema, o, "add-attribute", "Add a parallel label (attribute) to a level",
        [](db::SchemaEditor& e, SchemaOptions& x) { return e.addAttribute(x.name, x.other); });
    addAttribute->add_option("LEVEL", o->name, "The level")->required();
    addAttribute->add_option("NAME", o->other, "The attribute's name")->required();

    CLI::App* renameAttribute = addChange(*schema, o, "rename-attribute",
                                          "Rename an attribute (not a level's own: rename-level)",
                                          [](db::SchemaEditor& e, SchemaOptions& x) {
                                              return e.renameAttribute(x.name, x.other, x.third);
                                          });
    renameAttribute->add_option("LEVEL", o->name, "The level")->required();
    renameAttribute->add_option("OLD", o->other, "The attribute's name")->required();
    renameAttribute->add_option("NEW", o->third, "Its new name")->required();

    CLI::App* removeAttribute =
        addChange(*schema, o, "remove-attribute",
                  "Remove an attribute; refused while items carry its labels, unless --force",
                  [](db::SchemaEditor& e, SchemaOptions& x) {
                      return e.removeAttribute(x.name, x.other, x.force);
                  });
    removeAttribute->add_option("LEVEL", o->name, "The level")->required();
    removeAttribute->add_option("NAME", o->other, "The attribute")->required();
    removeAttribute->add_flag("--force", o->force, "Also delete its labels");

    CLI::App* addLink =
        addChange(*schema, o, "add-link", "Add a link definition from SUPER down to SUB",
                  [](db::SchemaEditor& e, SchemaOptions& x) {
                      return e.addLink(x.name, x.other, *schema::linkTypeFromName(x.type));
                  });
    addLink->add_option("SUPER", o->name, "The dominating level")->required();
    addLink->add_option("SUB", o->other, "The dominated level")->required();
    addLink->add_option("--type", o->type, "ONE_TO_MANY, MANY_TO_MANY or ONE_TO_ONE")
        ->check(CLI::IsMember(linkTypes))
        ->default_str("ONE_TO_MANY");

    CLI::App* removeLink =
        addChange(*schema, o, "remove-link",
                  "Remove a link definition; refused while items are linked by it, unless --force",
                  [](db::SchemaEditor& e, SchemaOptions& x) {
                      return e.removeLink(x.name, x.other, x.force);
                  });
    removeLink->add_option("SUPER", o->name, "The dominating level")->required();
    removeLink->add_option("SUB", o->other, "The dominated level")->required();
    removeLink->add_flag("--force", o->force, "Also delete the links");

    CLI::App* legal = addChange(
        *schema, o, "set-legal-labels",
        "Set the labels an attribute may take (edits are then checked); refused while existing "
        "labels are outside the set",
        [](db::SchemaEditor& e, SchemaOptions& x) {
            if (x.clear != x.labels.empty()) {
                throw Error(ErrorKind::kInvalidArgument, "schema set-legal-labels",
                            "give the labels, or --clear to allow any label");
            }
            const auto [level, attribute] = splitAttribute(x.name);
            return e.setLegalLabels(level, attribute, x.labels);
        });
    legal->add_option("LEVEL[:ATTRIBUTE]", o->name, "The attribute (default: the level's own)")
        ->required();
    legal->add_option("LABEL", o->labels, "The legal labels");
    legal->add_flag("--clear", o->clear, "Allow any label again");

    CLI::App* addGroup = addChange(
        *schema, o, "add-label-group",
        "Add a label group, queryable as `Attribute == NAME`: LEVEL[:ATTRIBUTE] NAME LABEL..., or "
        "--global NAME LABEL...",
        [](db::SchemaEditor& e, SchemaOptions& x) {
            std::vector<std::string> args = x.labels;
            const std::size_t need = x.global ? 2 : 3;
            if (args.size() < need) {
                throw Error(ErrorKind::kInvalidArgument, "schema add-label-group",
                            x.global ? "give NAME LABEL... after --global"
                                     : "give LEVEL[:ATTRIBUTE] NAME LABEL...");
            }
            std::string level, attribute;
            if (!x.global) {
                std::tie(level, attribute) = splitAttribute(args.front());
                args.erase(args.begin());
            }
            const std::string name = args.front();
            args.erase(args.begin());
            return e.addLabelGroup(level, attribute, name, args);
        });
    addGroup->add_option("ARGS", o->labels, "LEVEL[:ATTRIBUTE] NAME LABEL... (or NAME LABEL...)")
        ->required();
    addGroup->add_flag("--global", o->global, "A database-wide group (emuDB's labelGroups)");

    CLI::App* removeGroup = addChange(
        *schema, o, "remove-label-group",
        "Remove a label group: LEVEL[:ATTRIBUTE] NAME, or --global NAME",
        [](db::SchemaEditor& e, SchemaOptions& x) {
            const std::size_t need = x.global ? 1 : 2;
            if (x.labels.size() != need) {
                throw Error(ErrorKind::kInvalidArgument, "schema remove-label-group",
                            x.global ? "give NAME after --global" : "give LEVEL[:ATTRIBUTE] NAME");
            }
            if (x.global) return e.removeLabelGroup("", "", x.labels[0]);
            const auto [level, attribute] = splitAttribute(x.labels[0]);
            return e.removeLabelGroup(level, attribute, x.labels[1]);
        });
    removeGroup->add_option("ARGS", o->labels, "LEVEL[:ATTRIBUTE] NAME (or NAME)")->required();
    removeGroup->add_flag("--global", o->global, "A database-wide group");

    CLI::App* autobuild = addChange(
        *schema, o, "autobuild-links",
        "Link each SUB item to the SUPER item whose time span holds it (emuR's "
        "autobuild_linkFromTimes; ITEM levels by their derived times)",
        [](db::SchemaEditor& e, SchemaOptions& x) { return e.autobuildLinks(x.name, x.other); });
    autobuild->add_option("SUPER", o->name, "The dominating level")->required();
    autobuild->add_option("SUB", o->other, "The dominated level")->required();
}

const CommandRegistration kSchema{"", 37, addSchemaCommand};

}  // namespace

}  // namespace prosodb::cli
