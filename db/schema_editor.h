// db/schema_editor.h: the schema commands: levels, attributes, link definitions, legal labels
// and label groups changed in place, each one logged, undoable transaction.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "schema/edit.h"
#include "schema/hierarchy.h"

namespace prosodb::db {

class Corpus;

// What a schema command did: its edit-log entry and one line saying what changed (also kept
// in the entry, for `edit log`).
struct SchemaChange {
    schema::RowId edit = 0;
    std::string summary;
    std::size_t links = 0;  // autobuildLinks: the links it made.
};

// Every command is one transaction holding the change and its edit-log entry (operation
// "add-level", "rename-level", ..., no bundle). The entry's before and after hold the whole
// definitions (emuDB's DBconfig vocabulary) and the annotation data only one side has (the
// items of a removed level, the labels of a removed attribute, the links of a removed or
// autobuilt link definition), so that `edit undo` and `edit redo` replay it; they refuse
// (kConflict) when the definitions have changed since. A new command discards the undone
// entries. The query engine sees a change as soon as it is committed.
// Refusals leave the corpus unchanged: kNotFound for an unknown level, attribute, link or
// group; kConflict for a name that is taken (level and attribute names are unique across the
// corpus, since EQL names attributes without their level) or for removing what holds items,
// labels or links without `force` (the message says how many would go); kInvalidArgument for
// an empty name, a link that would break the definitions (a cycle, a level linked to itself, a
// second link between two levels), or legal labels that existing labels violate (how many).
// An attribute argument that is empty means the level's own attribute.
class SchemaEditor {
public:
    // user names who edits (non-empty), as recorded in the log.
    SchemaEditor(Corpus& corpus, std::string user);

    // A level, last in the display order, with one attribute of its own name.
    SchemaChange addLevel(const std::string& name, schema::LevelType type);
    SchemaChange renameLevel(const std::string& from, const std::string& to);
    // With force, also its items, their links and the level's link definitions.
    SchemaChange removeLevel(const std::string& name, bool force);

    SchemaChange addAttribute(const std::string& level, const std::string& name);
    SchemaChange renameAttribute(const std::string& level,
                                 const std::string& from,
                                 const std::string& to);
    // Not the level's own attribute; with force, also its labels.
    SchemaChange removeAttribute(const std::string& level, const std::string& name, bool force);

    SchemaChange addLink(const std::string& superLevel,
                         const std::string& subLevel,
                         schema::LinkType type);
    // With force, also the links between items of the two levels.
    SchemaChange removeLink(const std::string& superLevel, const std::string& subLevel, bool force);

    // Replaces the attribute's legal labels; an empty list allows any label.
    SchemaChange setLegalLabels(const std::string& level,
                                const std::string& attribute,
                                const std::vector<std::string>& labels);
    // An empty level makes a database-wide (global) group. values must be non-empty.
    SchemaChange addLabelGroup(const std::string& level,
                               const std::string& attribute,
                               const std::string& name,
                               const std::vector<std::string>& values);
    SchemaChange removeLabelGroup(const std::string& level,
                                  const std::string& attribute,
                                  const std::string& name);

    // emuR's autobuild_linkFromTimes: links each item of subLevel to the item of superLevel
    // whose time span holds its span (ITEM levels by their derived times; an EVENT superLevel
    // holds nothing). The link definition must exist; links already there stay; a ONE_TO_MANY
    // or ONE_TO_ONE sub item that has a parent gets no second one, and a ONE_TO_ONE parent no
    // second child. When there is no link to make, nothing is logged and edit is 0.
    SchemaChange autobuildLinks(const std::string& superLevel, const std::string& subLevel);

    // True for the operations above ("add-level", ...), which AnnotationEditor's undo and redo
    // hand to replay.
    static bool isSchemaOperation(const std::string& operation);
    // Replays a logged schema edit backwards (undo) or forwards, in the caller's transaction.
    void replay(const schema::EditRecord& record, bool undo);

private:
    Corpus& m_corpus;
    std::string m_user;
};

}  // namespace prosodb::db
