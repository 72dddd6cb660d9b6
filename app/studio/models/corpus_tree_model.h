// app/studio/models/corpus_tree_model.h: speakers > sessions (condition, repetition) > bundles, as
// a Qt item model read once from the corpus.
#pragma once

#include <QAbstractItemModel>
#include <QStringList>
#include <vector>

#include "db/corpus.h"
#include "schema/bundle_list.h"
#include "schema/session.h"

namespace prosodb::studio {

enum class CorpusNodeKind { kSpeaker, kSession, kBundle };

// Columns: name, detail (a session's condition and repetition, a bundle's duration and rate),
// and for bundles their annotator and status (with the number of comments). Each index's
// internal id is its node's position, so lookups are O(1). The item data role kRowIdRole gives
// the node's corpus row id (0 for the "no speaker" group); kAnnotatorRole a bundle's annotator
// ("" for nobody), kStatusRole its schema::BundleStatus as an int.
class CorpusTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    static constexpr int kRowIdRole = Qt::UserRole + 1;
    static constexpr int kKindRole = Qt::UserRole + 2;
    static constexpr int kAnnotatorRole = Qt::UserRole + 3;
    static constexpr int kStatusRole = Qt::UserRole + 4;
    enum Column { kNameColumn, kDetailColumn, kAnnotatorColumn, kStatusColumn, kColumns };

    explicit CorpusTreeModel(QObject* parent = nullptr);

    // Reads speakers, sessions, bundles and their work (four queries) and resets the model.
    void load(db::Corpus& corpus);
    // Reads one bundle's annotator, status and comments again (after they changed).
    void updateWork(db::Corpus& corpus, schema::RowId bundleId);
    // The annotators that have bundles, sorted.
    QStringList annotators() const;
    void clear();

    std::size_t bundleCount() const { return m_bundles; }
    // The index of a bundle's row, invalid when the model lacks it.
    QModelIndex bundleIndex(schema::RowId bundleId) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section,
                        Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    struct Node {
        CorpusNodeKind kind = CorpusNodeKind::kSpeaker;
        schema::RowId id = 0;
        int parent = -1;  // Node position; -1 for top-level speakers.
        int row = 0;
        QString name;
        QString detail;
        std::vector<int> children;
        QString annotator;  // Bundles only.
        schema::BundleStatus status = schema::BundleStatus::kTodo;
        int comments = 0;
    };
    std::vector<Node> m_nodes;
    std::vector<int> m_roots;
    std::size_t m_bundles = 0;
};

}  // namespace prosodb::studio
