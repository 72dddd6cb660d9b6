// db/internal/json_text.cpp: JSON string escaping.
#include "db/internal/json_text.h"

#include <fmt/format.h>

namespace prosodb::db::internal {

std::string jsonStringArray(const std::vector<std::string>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ',';
        out += '"';
        for (const char c : values[i]) {
            if (c == '"' || c == '\\') {
                out += '\\';
                out += c;
            } else if (static_cast<unsigned char>(c) < 0x20) {
                out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
            } else {
                out += c;
            }
        }
        out += '"';
    }
    return out + "]";
}

}  // namespace prosodb::db::internal
