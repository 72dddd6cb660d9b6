// db/internal/schema_state.h: the states a schema edit's log entry holds (the definitions in
// emuDB's DBconfig vocabulary, and the annotation data only one side has), and applying them.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {

// {"levelDefinitions": [{name, type, attributeDefinitions: [{name, type, legalLabels?,
// labelGroups?}]}], "linkDefinitions": [{type, superlevelName, sublevelName}], "labelGroups":
// [{name, values}]}: what _DBconfig.json holds of the hierarchy, in its order.
nlohmann::json definitionsJson(const schema::HierarchyDef& def);
// The inverse; kCorrupt naming `where` when the JSON is not such a document.
schema::HierarchyDef definitionsFromJson(const nlohmann::json& j, const std::string& where);

// What one bundle holds in one state of a schema edit and not in the other: whole items (with
// every label and their sequence index), labels of items that stay, links between items that
// stay or come and go with the items.
struct BundleData {
    std::int64_t bundleId = 0;
    std::vector<schema::Item> items;
    std::vector<std::pair<std::int64_t, schema::Label>> labels;  // (item local id, label)
    std::vector<schema::Link> links;

    bool empty() const { return items.empty() && labels.empty() && links.empty(); }
};

// [{"bundle", "items": [{level, id, seq, start?, dur?, point?, confidence?, labels: {}}],
// "labels": [[id, attribute, value]], "links": [[from, to, label]]}]
nlohmann::json bundleDataJson(const std::vector<BundleData>& data);
std::vector<BundleData> bundleDataFromJson(const nlohmann::json& j, const std::string& where);

// Takes the data out of a bundle's annotation (items with every link touching them), or puts
// it in (items at their sequence index among their level's). kConflict naming `where` when an
// item, label or link to take out is not there, or one to put in is there already (the
// bundle changed since the edit).
void removeBundleData(schema::Annotation& annotation,
                      const BundleData& data,
                      const std::string& where);
void addBundleData(schema::Annotation& annotation,
                   const BundleData& data,
                   const std::string& where);

}  // namespace prosodb::db::internal
