// schema/bundle_list.cpp: status names.
#include "schema/bundle_list.h"

#include <cctype>

namespace prosodb::schema {

std::string_view bundleStatusName(BundleStatus status) {
    switch (status) {
        case BundleStatus::kTodo:
            return "todo";
        case BundleStatus::kInProgress:
            return "in progress";
        case BundleStatus::kFinished:
            return "finished";
    }
    return "todo";
}

std::optional<BundleStatus> parseBundleStatus(std::string_view text) {
    std::string s;
    for (char c : text) {
        const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        s += lower == '-' || lower == '_' ? ' ' : lower;
    }
    if (s == "todo") return BundleStatus::kTodo;
    if (s == "in progress") return BundleStatus::kInProgress;
    if (s == "finished") return BundleStatus::kFinished;
    return std::nullopt;
}

}  // namespace prosodb::schema
