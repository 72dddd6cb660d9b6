// app/studio/panels/corpus_browser.h: the corpus tree (speakers, sessions, bundles with their
// annotator and status) with filters by name, annotator and status.
#pragma once

#include <QWidget>
#include <optional>

#include "schema/bundle_list.h"
#include "schema/session.h"

class QComboBox;
class QLineEdit;
class QTreeView;

namespace prosodb::db {
class Corpus;
}

namespace prosodb::studio {

class BundleFilterProxy;
class CorpusTreeModel;

class CorpusBrowser : public QWidget {
    Q_OBJECT
public:
    explicit CorpusBrowser(QWidget* parent = nullptr);

    void load(db::Corpus& corpus);
    void clear();
    // Shows bundles whose name contains `text`, with their sessions and speakers.
    void setFilter(const QString& text);
    // Shows only this annotator's bundles ("" for nobody's; nullopt: anyone's), as the
    // annotator box chooses; false when the box has no such annotator.
    bool setAnnotatorFilter(const std::optional<QString>& annotator);
    // Shows only bundles of this status (nullopt: any), as the status box chooses.
    void setStatusFilter(std::optional<schema::BundleStatus> status);
    // Reads one bundle's annotator and status again after they changed, keeping the filters.
    void updateWork(db::Corpus& corpus, schema::RowId bundleId);
    // Selects the bundle's row and scrolls to it, without emitting bundleActivated.
    void select(schema::RowId bundleId);
    // The selected bundle, 0 when none.
    schema::RowId selectedBundle() const;

    CorpusTreeModel* model() const { return m_model; }
    QTreeView* view() const { return m_view; }

signals:
    void bundleActivated(prosodb::schema::RowId bundleId);

private:
    void fillAnnotators();

    CorpusTreeModel* m_model;
    BundleFilterProxy* m_proxy;
    QTreeView* m_view;
    QLineEdit* m_filter;
    QComboBox* m_annotator;
    QComboBox* m_status;
};

}  // namespace prosodb::studio
