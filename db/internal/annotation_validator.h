// db/internal/annotation_validator.h: checks a bundle's annotation against the hierarchy's
// definitions before anything is written.
#pragma once

#include <cstdint>
#include <string>

#include "schema/hierarchy.h"

namespace prosodb::db::internal {

// Throws kInvalidArgument naming the bundle (`where`), the item's local id and level, and
// the rule broken; see HierarchyStore::writeAnnotation for the rules. samples is the
// bundle's length in samples per channel (times must lie within [0, samples]).
void validateAnnotation(const schema::HierarchyDef& def,
                        const schema::Annotation& annotation,
                        std::int64_t samples,
                        const std::string& where);

}  // namespace prosodb::db::internal
