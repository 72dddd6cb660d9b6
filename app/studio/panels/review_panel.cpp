// app/studio/panels/review_panel.cpp: the least confident boundaries as a list.
#include "app/studio/panels/review_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "app/studio/models/corpus_session.h"
#include "db/corpus.h"
#include "db/session_store.h"
#include "schema/time.h"

namespace prosodb::studio {

namespace {

enum ReviewColumn { kReviewBundle, kReviewLevel, kReviewLabel, kReviewTime, kReviewConfidence };

}  // namespace

ReviewPanel::ReviewPanel(CorpusSession* session, QWidget* parent)
    : QDockWidget(tr("Review"), parent),
      m_bundles(new QComboBox),
      m_list(new QTreeWidget),
      m_count(new QLabel),
      m_session(session) {
    setObjectName(QStringLiteral("review"));
    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setHeaderLabels(
        {tr("Bundle"), tr("Level"), tr("Label"), tr("Time (s)"), tr("Confidence")});
    m_list->header()->setStretchLastSection(true);
    // Wide enough for all five columns of "0000/msajc003  Phonetic  hh  2.640  0.201".
    m_list->setMinimumWidth(430);
    m_bundles->addItem(tr("All bundles"), QVariant::fromValue<qlonglong>(0));
    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Bundle")));
    top->addWidget(m_bundles, 1);
    top->addWidget(m_count);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(m_list, 1);
    setWidget(body);
    connect(m_bundles, &QComboBox::currentIndexChanged, this, [this] { reload(); });
    connect(m_list, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item) { choose(m_list->indexOfTopLevelItem(item)); });
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible && m_stale) reload();
    });
    if (!session) return;
    connect(session, &CorpusSession::aboutToClose, this, [this] {
        m_list->clear();
        m_rows.clear();
        const QSignalBlocker block(m_bundles);
        while (m_bundles->count() > 1) m_bundles->removeItem(1);
        m_count->clear();
    });
    connect(session, &CorpusSession::opened, this, &ReviewPanel::refreshBundles);
    refresh();
}

double ReviewPanel::seconds(const db::ReviewBoundary& b) {
    return schema::segmentStartSeconds(b.sample, b.sampleRate);
}

void ReviewPanel::refresh() {
    m_stale = true;
    if (isVisible()) reload();
}

void ReviewPanel::refreshBundles() {
    m_bundlesStale = true;
    refresh();
}

schema::RowId ReviewPanel::bundleFilter() const {
    return m_bundles->currentData().toLongLong();
}

bool ReviewPanel::setBundleFilter(schema::RowId bundleId) {
    if (m_bundlesStale) fillBundles();
    const int index = m_bundles->findData(QVariant::fromValue<qlonglong>(bundleId));
    if (index < 0) return false;
    if (index == m_bundles->currentIndex()) {
        reload();
    } else {
        m_bundles->setCurrentIndex(index);  // Reloads.
    }
    return true;
}

bool ReviewPanel::choose(int row) {
    if (m_stale) reload();
    if (row < 0 || row >= rowCount()) return false;
    m_list->setCurrentItem(m_list->topLevelItem(row));
    emit boundaryChosen(m_rows[static_cast<std::size_t>(row)]);
    return true;
}

// The filter lists every bundle; the one chosen stays chosen when it still exists.
void ReviewPanel::fillBundles() {
    if (!m_session || !m_session->isOpen()) return;
    m_bundlesStale = false;
    const schema::RowId chosen = bundleFilter();
    const QSignalBlocker block(m_bundles);
    while (m_bundles->count() > 1) m_bundles->removeItem(1);
    for (const schema::Bundle& b : m_session->corpus()->sessions().bundles()) {
        m_bundles->addItem(QString::fromStdString(b.sessionName + "/" + b.name),
                           QVariant::fromValue<qlonglong>(b.id));
    }
    m_bundles->setCurrentIndex(
        std::max(0, m_bundles->findData(QVariant::fromValue<qlonglong>(chosen))));
}

void ReviewPanel::reload() {
    if (m_bundlesStale) fillBundles();
    m_stale = false;
    m_list->clear();
    m_rows.clear();
    if (!m_session || !m_session->isOpen()) return;
    const schema::RowId filter = bundleFilter();
    m_rows = m_session->corpus()->hierarchy().leastConfident(
        filter ? std::optional<schema::RowId>(filter) : std::nullopt, kMaxRows);
    QList<QTreeWidgetItem*> items;
    for (const db::ReviewBoundary& b : m_rows) {
        auto* row = new QTreeWidgetItem;
        row->setText(kReviewBundle, QString::fromStdString(b.session + "/" + b.bundle));
        row->setText(kReviewLevel, QString::fromStdString(b.level));
        row->setText(kReviewLabel, QString::fromStdString(b.label));
        row->setText(kReviewTime, QString::number(seconds(b), 'f', 3));
        row->setText(kReviewConfidence, QString::number(b.confidence, 'f', 3));
        row->setTextAlignment(kReviewTime, Qt::AlignRight | Qt::AlignVCenter);
        row->setTextAlignment(kReviewConfidence, Qt::AlignRight | Qt::AlignVCenter);
        items << row;
    }
    m_list->addTopLevelItems(items);
    for (int c = 0; c < kReviewConfidence; ++c) m_list->resizeColumnToContents(c);
    m_count->setText(tr("%n boundary(ies)", nullptr, rowCount()));
}

}  // namespace prosodb::studio
