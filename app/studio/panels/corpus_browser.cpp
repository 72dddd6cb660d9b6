// app/studio/panels/corpus_browser.cpp: the corpus tree and its filter.
#include "app/studio/panels/corpus_browser.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QTreeView>
#include <QVBoxLayout>
#include <algorithm>

#include "app/studio/models/bundle_filter_proxy.h"
#include "app/studio/models/corpus_tree_model.h"

namespace prosodb::studio {

CorpusBrowser::CorpusBrowser(QWidget* parent)
    : QWidget(parent),
      m_model(new CorpusTreeModel(this)),
      m_proxy(new BundleFilterProxy(this)),
      m_view(new QTreeView(this)),
      m_filter(new QLineEdit(this)),
      m_annotator(new QComboBox(this)),
      m_status(new QComboBox(this)) {
    m_proxy->setSourceModel(m_model);
    m_view->setModel(m_proxy);
    m_view->setUniformRowHeights(true);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->header()->setStretchLastSection(true);
    m_filter->setPlaceholderText(tr("Filter bundles"));
    m_filter->setClearButtonEnabled(true);
    m_status->addItem(tr("Any status"));
    for (schema::BundleStatus s : {schema::BundleStatus::kTodo, schema::BundleStatus::kInProgress,
                                   schema::BundleStatus::kFinished})
        m_status->addItem(tr(schema::bundleStatusName(s).data()), static_cast<int>(s));
    fillAnnotators();
    auto* filters = new QHBoxLayout;
    filters->setContentsMargins(0, 0, 0, 0);
    filters->addWidget(m_annotator, 1);
    filters->addWidget(m_status, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 0, 4);
    layout->addWidget(m_filter);
    layout->addLayout(filters);
    layout->addWidget(m_view, 1);
    connect(m_filter, &QLineEdit::textChanged, this, &CorpusBrowser::setFilter);
    connect(m_annotator, &QComboBox::currentIndexChanged, this, [this](int i) {
        const QVariant v = m_annotator->itemData(i);
        m_proxy->setAnnotatorFilter(v.isValid() ? std::optional<QString>(v.toString())
                                                : std::nullopt);
        if (m_proxy->filtering()) m_view->expandAll();
    });
    connect(m_status, &QComboBox::currentIndexChanged, this, [this](int i) {
        const QVariant v = m_status->itemData(i);
        m_proxy->setStatusFilter(v.isValid()
                                     ? std::optional(static_cast<schema::BundleStatus>(v.toInt()))
                                     : std::nullopt);
        if (m_proxy->filtering()) m_view->expandAll();
    });
    auto open = [this](const QModelIndex& index) {
        const QModelIndex source = m_proxy->mapToSource(index);
        if (source.data(CorpusTreeModel::kKindRole).toInt() !=
            static_cast<int>(CorpusNodeKind::kBundle))
            return;
        emit bundleActivated(source.data(CorpusTreeModel::kRowIdRole).toLongLong());
    };
    connect(m_view, &QTreeView::activated, this, open);
    connect(m_view, &QTreeView::clicked, this, open);
}

void CorpusBrowser::fillAnnotators() {
    const QVariant current = m_annotator->currentData();
    const QSignalBlocker block(m_annotator);
    m_annotator->clear();
    m_annotator->addItem(tr("Any annotator"));
    m_annotator->addItem(tr("(nobody)"), QString());
    for (const QString& name : m_model->annotators()) m_annotator->addItem(name, name);
    const int keep = current.isValid() ? m_annotator->findData(current) : 0;
    m_annotator->setCurrentIndex(keep < 0 ? 0 : keep);
    if (keep < 0) m_proxy->setAnnotatorFilter(std::nullopt);
}

bool CorpusBrowser::setAnnotatorFilter(const std::optional<QString>& annotator) {
    const int i = annotator ? m_annotator->findData(*annotator) : 0;
    if (i < 0) return false;
    m_annotator->setCurrentIndex(i);
    return true;
}

void CorpusBrowser::setStatusFilter(std::optional<schema::BundleStatus> status) {
    m_status->setCurrentIndex(status ? m_status->findData(static_cast<int>(*status)) : 0);
}

void CorpusBrowser::updateWork(db::Corpus& corpus, schema::RowId bundleId) {
    m_model->updateWork(corpus, bundleId);
    fillAnnotators();
    m_proxy->invalidate();
}

void CorpusBrowser::load(db::Corpus& corpus) {
    m_model->load(corpus);
    fillAnnotators();
    // Small corpora open fully; big ones show their speakers and sessions only.
    if (m_model->bundleCount() <= 500) {
        m_view->expandAll();
    } else {
        m_view->expandToDepth(0);
    }
    m_view->resizeColumnToContents(0);
    // Collapsed sessions would size the column to their names only, eliding the bundles'.
    m_view->header()->resizeSection(0, std::max(m_view->header()->sectionSize(0), 170));
}

void CorpusBrowser::clear() {
    m_model->clear();
    fillAnnotators();
}

void CorpusBrowser::setFilter(const QString& text) {
    if (m_filter->text() != text) m_filter->setText(text);
    m_proxy->setNameFilter(text);
    if (m_proxy->filtering()) m_view->expandAll();
}

void CorpusBrowser::select(schema::RowId bundleId) {
    const QModelIndex index = m_proxy->mapFromSource(m_model->bundleIndex(bundleId));
    if (!index.isValid()) return;
    m_view->setCurrentIndex(index);
    m_view->scrollTo(index);
}

schema::RowId CorpusBrowser::selectedBundle() const {
    const QModelIndex source = m_proxy->mapToSource(m_view->currentIndex());
    if (!source.isValid() || source.data(CorpusTreeModel::kKindRole).toInt() !=
                                 static_cast<int>(CorpusNodeKind::kBundle)) {
        return 0;
    }
    return source.data(CorpusTreeModel::kRowIdRole).toLongLong();
}

}  // namespace prosodb::studio
