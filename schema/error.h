// schema/error.h: the one error vocabulary every layer throws and only the CLI and studio catch.
#pragma once

#include <stdexcept>
#include <string>

namespace prosodb::schema {

// What went wrong, coarse enough for a caller to choose an exit code or a dialog.
enum class ErrorKind {
    kInvalidArgument,  // A value out of its range or of the wrong kind (bad usage or bad input).
    kParse,            // A file or a query that does not follow its format.
    kIo,               // A file that cannot be opened, read or written.
    kNotFound,         // A session, bundle, level, track... that does not exist.
    kConflict,         // The operation would break the corpus (duplicate name, crossing boundary).
    kCorrupt,          // A corpus or file that is damaged or not what it claims to be.
    kUnsupported,      // A corpus from a newer prosodb, a codec libsndfile lacks.
    kBusy,             // Another process holds the corpus for writing.
};

// Returns a lower-case word for the kind ("parse", "io", ...), for messages and logs.
const char* errorKindName(ErrorKind kind);

// An expected failure: bad input, a missing file, a refused edit. Bugs are asserts, not Errors.
// `where` names the place: "a.TextGrid:42", "bundle 0000/msajc003", "corpus c.prosodb".
// `message` names the offending value with its unit ("sample rate 0 Hz is not positive").
class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, std::string where, std::string message);

    ErrorKind kind() const noexcept { return m_kind; }
    const std::string& where() const noexcept { return m_where; }
    const std::string& message() const noexcept { return m_message; }

    // Returns a copy whose place is "outer: where", so context grows as the error travels up.
    Error within(const std::string& outer) const;

private:
    ErrorKind m_kind;
    std::string m_where;
    std::string m_message;
};

}  // namespace prosodb::schema
