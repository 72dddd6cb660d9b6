// db/transaction.cpp: transactions over the nesting levels of internal::Database.
#include "db/transaction.h"

#include "db/internal/sqlite.h"

namespace prosodb::db {

Transaction::Transaction(internal::Database& db) : m_db(&db) {
    m_db->beginLevel();
}

Transaction::~Transaction() {
    if (m_open && m_db) m_db->rollbackLevel();
}

Transaction::Transaction(Transaction&& other) noexcept : m_db(other.m_db), m_open(other.m_open) {
    other.m_db = nullptr;
    other.m_open = false;
}

void Transaction::commit() {
    m_db->commitLevel();
    m_open = false;
}

}  // namespace prosodb::db
