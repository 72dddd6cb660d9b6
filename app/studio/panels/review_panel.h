// app/studio/panels/review_panel.h: the dock listing the aligner's least confident boundaries,
// to be checked and fixed in the signal view.
#pragma once

#include <QDockWidget>
#include <QPointer>
#include <vector>

#include "db/hierarchy_store.h"

class QComboBox;
class QLabel;
class QTreeWidget;

namespace prosodb::studio {

class CorpusSession;

// Rows of db::HierarchyStore::leastConfident (bundle, level, label, time in seconds, confidence),
// least confident first, at most kMaxRows, for every bundle or the one chosen in the filter.
// Read when a corpus opens and on refresh() (after a segmentation or an edit: a boundary moved
// in the editor has its confidence cleared and leaves the list; an undo brings it back). While
// the dock is hidden, refresh() only notes the list is stale; it is read when shown. Choosing
// a row (activating it, or choose()) emits boundaryChosen.
class ReviewPanel : public QDockWidget {
    Q_OBJECT
public:
    static constexpr int kMaxRows = 500;

    // Lists the boundaries of `session`'s corpus, whichever is open (cleared when it is about to
    // close); a session destroyed before the panel reads as no corpus.
    explicit ReviewPanel(CorpusSession* session, QWidget* parent = nullptr);

    // Reads the boundaries again, now or when shown (after an edit: edits add no bundles).
    void refresh();
    // Reads the bundles for the filter too (after a job, which may add some), keeping the
    // filter's bundle when it still exists.
    void refreshBundles();
    // Only this bundle's boundaries (0: every bundle's); false when the filter has no such bundle.
    bool setBundleFilter(schema::RowId bundleId);
    schema::RowId bundleFilter() const;

    int rowCount() const { return static_cast<int>(m_rows.size()); }
    // The boundary of row `row` (0-based, as listed); `row` must be < rowCount().
    const db::ReviewBoundary& boundary(int row) const { return m_rows[static_cast<size_t>(row)]; }
    // Selects row `row` and emits boundaryChosen; false when there is no such row.
    bool choose(int row);
    QTreeWidget* list() const { return m_list; }

    // Seconds of a boundary, at a segment start's convention (schema::segmentStartSeconds:
    // half a sample before the first sample of the segment; 0 at sample 0).
    static double seconds(const db::ReviewBoundary& boundary);

signals:
    void boundaryChosen(const db::ReviewBoundary& boundary);

private:
    void reload();
    void fillBundles();

    QComboBox* m_bundles;
    QTreeWidget* m_list;
    QLabel* m_count;
    QPointer<CorpusSession> m_session;
    bool m_stale = false;
    bool m_bundlesStale = true;
    std::vector<db::ReviewBoundary> m_rows;
};

}  // namespace prosodb::studio
