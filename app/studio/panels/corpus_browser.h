// app/studio/panels/corpus_browser.h: the corpus tree (speakers, sessions, bundles) with a name
// filter.
#pragma once

#include <QWidget>

#include "schema/session.h"

class QLineEdit;
class QSortFilterProxyModel;
class QTreeView;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

class CorpusTreeModel;

class CorpusBrowser : public QWidget {
    Q_OBJECT
public:
    explicit CorpusBrowser(QWidget* parent = nullptr);

    void load(db::Corpus& corpus);
    void clear();
    // Shows bundles whose name contains `text`, with their sessions and speakers.
    void setFilter(const QString& text);
    // Selects the bundle's row and scrolls to it, without emitting bundleActivated.
    void select(schema::RowId bundleId);
    // The selected bundle, 0 when none.
    schema::RowId selectedBundle() const;

    CorpusTreeModel* model() const { return m_model; }
    QTreeView* view() const { return m_view; }

signals:
    void bundleActivated(prosodb::schema::RowId bundleId);

private:
    CorpusTreeModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QTreeView* m_view;
    QLineEdit* m_filter;
};

}  // namespace prosodb::studio
