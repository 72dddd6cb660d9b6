// db/transaction.h: an all-or-nothing group of corpus writes.
#pragma once

namespace prosodb::db {

namespace internal {
class Database;
}

// Rolls back on destruction unless commit() was called. Transactions nest (inner ones are
// savepoints); the outermost takes the corpus's write lock at once, waiting up to 5 s for
// another writer, then failing with kBusy ("corpus is busy").
class Transaction {
public:
    explicit Transaction(internal::Database& db);
    ~Transaction();
    Transaction(Transaction&& other) noexcept;
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    Transaction& operator=(Transaction&&) = delete;

    // Makes the writes durable (outermost) or part of the enclosing transaction (inner).
    void commit();

private:
    internal::Database* m_db;
    bool m_open = true;
};

}  // namespace prosodb::db
