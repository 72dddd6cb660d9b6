// app/studio/panels/corpus_browser.cpp: the corpus tree and its filter.
#include "app/studio/panels/corpus_browser.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>
#include <algorithm>

#include "app/studio/models/corpus_tree_model.h"

namespace prosodb::studio {

CorpusBrowser::CorpusBrowser(QWidget* parent)
    : QWidget(parent),
      m_model(new CorpusTreeModel(this)),
      m_proxy(new QSortFilterProxyModel(this)),
      m_view(new QTreeView(this)),
      m_filter(new QLineEdit(this)) {
    m_proxy->setSourceModel(m_model);
    m_proxy->setRecursiveFilteringEnabled(true);
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setFilterKeyColumn(0);
    m_view->setModel(m_proxy);
    m_view->setUniformRowHeights(true);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->header()->setStretchLastSection(true);
    m_filter->setPlaceholderText(tr("Filter bundles"));
    m_filter->setClearButtonEnabled(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 0, 4);
    layout->addWidget(m_filter);
    layout->addWidget(m_view, 1);
    connect(m_filter, &QLineEdit::textChanged, this, &CorpusBrowser::setFilter);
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

void CorpusBrowser::load(db::Corpus& corpus) {
    m_model->load(corpus);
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
}

void CorpusBrowser::setFilter(const QString& text) {
    if (m_filter->text() != text) m_filter->setText(text);
    m_proxy->setFilterFixedString(text);
    if (!text.isEmpty()) m_view->expandAll();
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
