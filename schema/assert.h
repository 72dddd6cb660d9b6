// schema/assert.h: PROSODB_ASSERT, the contract checks (bugs, not input errors) that debug and
// sanitizer builds turn on.
#pragma once

namespace prosodb::schema {

// Prints "prosodb: contract violated at FILE:LINE: CONDITION (MESSAGE)" to stderr and aborts.
// Called only by PROSODB_ASSERT.
[[noreturn]] void contractViolated(const char* condition,
                                   const char* file,
                                   int line,
                                   const char* message);

// Whether this build checks PROSODB_ASSERT (so that a test can say why it skips).
constexpr bool kAssertsEnabled =
#if defined(PROSODB_ENABLE_ASSERTS)
    true;
#else
    false;
#endif

}  // namespace prosodb::schema

// PROSODB_ASSERT(condition, message): a contract between callers inside prosodb (a pointer and
// its length, an index in range), never a check of user input, which gets a schema::Error.
// With PROSODB_ENABLE_ASSERTS (debug, sanitizer and fuzzing builds) a false condition aborts
// with the message; otherwise the condition is type-checked but not evaluated, so that the
// release build pays nothing.
#if defined(PROSODB_ENABLE_ASSERTS)
#define PROSODB_ASSERT(condition, message) \
    ((condition) ? static_cast<void>(0)    \
                 : ::prosodb::schema::contractViolated(#condition, __FILE__, __LINE__, message))
#else
#define PROSODB_ASSERT(condition, message) static_cast<void>(sizeof(!(condition)))
#endif
