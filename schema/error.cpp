// schema/error.cpp: the error type's formatting.
#include "schema/error.h"

#include <utility>

namespace prosodb::schema {

namespace {

std::string describe(const std::string& where, const std::string& message) {
    return where.empty() ? message : where + ": " + message;
}

}  // namespace

const char* errorKindName(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::kInvalidArgument:
            return "invalid argument";
        case ErrorKind::kParse:
            return "parse";
        case ErrorKind::kIo:
            return "io";
        case ErrorKind::kNotFound:
            return "not found";
        case ErrorKind::kConflict:
            return "conflict";
        case ErrorKind::kCorrupt:
            return "corrupt";
        case ErrorKind::kUnsupported:
            return "unsupported";
        case ErrorKind::kBusy:
            return "busy";
    }
    return "unknown";
}

Error::Error(ErrorKind kind, std::string where, std::string message)
    : std::runtime_error(describe(where, message)),
      m_kind(kind),
      m_where(std::move(where)),
      m_message(std::move(message)) {}

Error Error::within(const std::string& outer) const {
    return Error(m_kind, m_where.empty() ? outer : outer + ": " + m_where, m_message);
}

}  // namespace prosodb::schema
