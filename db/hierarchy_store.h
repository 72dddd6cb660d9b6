// db/hierarchy_store.h: level, attribute and link definitions; items, labels, links; dominance.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "schema/hierarchy.h"

namespace prosodb::db {

namespace internal {
class Database;
}

struct LevelCount {
    std::string level;
    schema::LevelType type = schema::LevelType::kItem;
    std::int64_t items = 0;
};

// A boundary an aligner placed, with its confidence (schema::Item::confidence).
struct ReviewBoundary {
    schema::RowId bundleId = 0;
    std::string session;
    std::string bundle;
    std::string level;
    std::int64_t localId = 0;
    std::string label;        // The item's own label (its level's first attribute); "" if none.
    std::int64_t sample = 0;  // The boundary: the item's sample_start, or its point.
    double sampleRate = 0.0;  // Hz, the bundle's.
    double confidence = 0.0;  // [0, 1].
};

// A bundle's annotation checked against the definitions (the rules of writeAnnotation) with
// its dominance closure, derived times and sequence indexes computed: all of a write that
// needs no database, so that an import can prepare bundles on worker threads. Items are
// referred to by their index in annotation.items.
struct PreparedAnnotation {
    schema::Annotation annotation;
    std::int64_t samples = 0;           // The bundle length the times were checked against.
    std::vector<std::uint16_t> levels;  // Per item: its level's position in the definitions.
    std::vector<std::int64_t> seqIdx;   // Per item: 0-based order within its level.
    std::vector<std::uint16_t>
        attributes;  // Per label, in item then label order: the attribute's position in its level.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> links;  // (from, to), sorted.
    std::vector<std::pair<std::uint32_t, std::uint32_t>>
        dominance;  // (ancestor, descendant), sorted.
    std::vector<std::optional<std::pair<std::int64_t, std::int64_t>>>
        times;  // Per item: ITEM levels' derived start and end.
};

// Validates and derives; kInvalidArgument naming `where` as writeAnnotation refuses. Safe on
// any thread (reads only its arguments).
PreparedAnnotation prepareAnnotation(const schema::HierarchyDef& def,
                                     schema::Annotation annotation,
                                     std::int64_t samples,
                                     const std::string& where);

// Reached through Corpus::hierarchy(). The store keeps two derived things in step with every
// write: the dominance closure (every ancestor-descendant pair, across any number of levels)
// and the times of ITEM-level items (from their SEGMENT descendants, else their EVENT ones).
class HierarchyStore {
public:
    explicit HierarchyStore(internal::Database& db);
    ~HierarchyStore();
    HierarchyStore(const HierarchyStore&) = delete;
    HierarchyStore& operator=(const HierarchyStore&) = delete;

    schema::HierarchyDef definitions() const;

    // Replaces every definition. kConflict when the corpus holds any item; kInvalidArgument
    // when the definitions contradict themselves (see validate below).
    void setDefinitions(const schema::HierarchyDef& def);
    // Appends a level, or a link definition between existing levels, keeping the rest.
    void addLevel(const schema::LevelDef& level);
    void addLinkDef(const schema::LinkDef& link);
    // Makes the stored definitions `def` in place (the schema commands, db/schema_editor.h):
    // levels and attributes are matched by name and keep their rows, and so their items and
    // labels; legal labels, label groups and link definitions are rewritten in def's order.
    // kInvalidArgument as validate; kConflict when a level to drop still holds items, an
    // attribute to drop still holds labels, or a kept level would change its type.
    void reconcileDefinitions(const schema::HierarchyDef& def);
    // Renames a level (with its first attribute, which bears its name) or a further attribute,
    // keeping its rows. kNotFound for an unknown level or attribute, kConflict when the new name
    // is taken on that level, kInvalidArgument for an empty name or for renaming a level's
    // first attribute (rename the level instead).
    void renameLevel(const std::string& from, const std::string& to);
    void renameAttribute(const std::string& level, const std::string& from, const std::string& to);

    // kInvalidArgument unless: level names are unique and non-empty, each level's first
    // attribute has the level's name, attribute names are unique per level, links join two
    // distinct existing levels at most once, and the links form no cycle.
    static void validate(const schema::HierarchyDef& def, const std::string& where);

    // Replaces the bundle's whole annotation with `annotation`. seq_idx follows the order of
    // the items of each level in annotation.items. Refused (kInvalidArgument, nothing written)
    // when an item names an unknown level or attribute, a SEGMENT lacks start and duration
    // or overlaps its predecessor, an EVENT lacks its point, a time lies outside the audio,
    // a label is not among its attribute's legal labels, a local id repeats, or a link joins
    // items with no link definition between their levels or breaks a ONE_TO_MANY/ONE_TO_ONE.
    void writeAnnotation(schema::RowId bundleId, const schema::Annotation& annotation);
    // Writes the times and labels of the items `changed` (local ids) of `annotation`, an
    // annotation read from this bundle whose other items, links and order are as stored, as a
    // boundary move or a relabelling leaves them; the derived times follow, the dominance
    // closure (links unchanged) stays. Validated whole and refused as writeAnnotation is, but
    // rewrites a few rows instead of the bundle's every row.
    void updateItems(schema::RowId bundleId,
                     const schema::Annotation& annotation,
                     const std::vector<std::int64_t>& changed);
    // The same for an annotation prepared against this corpus's definitions, with the
    // statements kept prepared from one call to the next (the bulk path of an import).
    // kInvalidArgument when it was prepared against other definitions or another length
    // than the bundle's; kNotFound for no such bundle.
    void writePrepared(schema::RowId bundleId, const PreparedAnnotation& prepared);
    // The bundle's items (ordered by level, then seq_idx) with derived times, and its links.
    schema::Annotation readAnnotation(schema::RowId bundleId) const;
    // One level's items of one bundle in sequence order.
    std::vector<schema::Item> items(schema::RowId bundleId, const std::string& level) const;

    // Items per level, over the whole corpus or one bundle, in level order.
    std::vector<LevelCount> itemCounts(std::optional<schema::RowId> bundleId = std::nullopt) const;

    // Local ids of the items on `level` that the item dominates (descendants) or that
    // dominate it (ancestors), through any number of levels, in sequence order.
    std::vector<std::int64_t> descendants(schema::RowId bundleId,
                                          std::int64_t localId,
                                          const std::string& level) const;
    std::vector<std::int64_t> ancestors(schema::RowId bundleId,
                                        std::int64_t localId,
                                        const std::string& level) const;

    // Boundaries with a confidence, least confident first (ties: session, bundle, level
    // position, time), at most `limit` (0: all); only the bundle's when bundleId is set.
    std::vector<ReviewBoundary> leastConfident(std::optional<schema::RowId> bundleId,
                                               std::size_t limit) const;

    // Recomputes the bundle's dominance closure and derived times from its links and items.
    void rebuildDerived(schema::RowId bundleId);

private:
    std::vector<std::int64_t> related(schema::RowId bundleId,
                                      std::int64_t localId,
                                      const std::string& level,
                                      bool down) const;
    // Inserts the levels at positions firstPosition, firstPosition + 1, ... and the links and
    // groups.
    void insertDefinitions(const schema::HierarchyDef& def, std::int64_t firstPosition);

    // The definitions, read again only when this connection changed them or another
    // process committed since the last read (SQLite's data_version).
    const schema::HierarchyDef& cachedDefinitions() const;

    struct Writer;  // The insert statements and the definitions' row ids (hierarchy_items.cpp).
    Writer& writer();

    internal::Database& m_db;
    std::unique_ptr<Writer> m_writer;
    mutable std::optional<schema::HierarchyDef> m_cache;
    mutable std::int64_t m_cacheVersion = -1;
    mutable std::uint64_t m_cacheGeneration =
        0;  // Counts the reads of m_cache, for m_writer's row ids.
};

}  // namespace prosodb::db
